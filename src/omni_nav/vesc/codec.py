"""VESC packet codec: framing, CRC-16/XMODEM, commands and replies (bytes only).

Framing (vedderb/bldc comm/packet.c): start 0x02 + 1-byte length (payload
<= 255), 0x03 + 2-byte length (256..65535) or 0x04 + 3-byte length (never
valid below the firmware's 512-byte PACKET_MAX_PL_LEN, so never framed here); the
payload; CRC-16/XMODEM of the payload, big-endian; end byte 0x03.  The
streaming decoder follows the firmware: on any invalid frame it moves one
byte forward and tries again.  All integers are big-endian two's
complement; scaled values are truncated toward zero.  Facts:
``shared/reference/vesc_protocol.md``.
"""
import struct
from dataclasses import dataclass, field

COMM_FW_VERSION = 0
COMM_GET_VALUES = 4
COMM_SET_DUTY = 5
COMM_SET_CURRENT = 6
COMM_SET_CURRENT_BRAKE = 7
COMM_SET_RPM = 8
COMM_SET_POS = 9
COMM_REBOOT = 29
COMM_ALIVE = 30
COMM_FORWARD_CAN = 34
COMM_GET_VALUES_SELECTIVE = 50

MAX_PAYLOAD = 512          # PACKET_MAX_PL_LEN of the firmware

FAULT_NAMES = (
    'NONE', 'OVER_VOLTAGE', 'UNDER_VOLTAGE', 'DRV', 'ABS_OVER_CURRENT', 'OVER_TEMP_FET',
    'OVER_TEMP_MOTOR', 'GATE_DRIVER_OVER_VOLTAGE', 'GATE_DRIVER_UNDER_VOLTAGE', 'MCU_UNDER_VOLTAGE',
    'BOOTING_FROM_WATCHDOG_RESET', 'ENCODER_SPI', 'ENCODER_SINCOS_BELOW_MIN_AMPLITUDE',
    'ENCODER_SINCOS_ABOVE_MAX_AMPLITUDE', 'FLASH_CORRUPTION', 'HIGH_OFFSET_CURRENT_SENSOR_1',
    'HIGH_OFFSET_CURRENT_SENSOR_2', 'HIGH_OFFSET_CURRENT_SENSOR_3', 'UNBALANCED_CURRENTS', 'BRK',
    'RESOLVER_LOT', 'RESOLVER_DOS', 'RESOLVER_LOS', 'FLASH_CORRUPTION_APP_CFG',
    'FLASH_CORRUPTION_MC_CFG', 'ENCODER_NO_MAGNET', 'ENCODER_MAGNET_TOO_STRONG', 'PHASE_FILTER',
    'ENCODER_FAULT', 'LV_OUTPUT_FAULT', 'ENCODER_SLIP', 'OVERSPEED', 'UNDERSPEED', 'ABS_OVERSPEED')


class CodecError(ValueError):
    """A payload cannot be encoded or decoded."""


def _crc_table():
    table = []
    for byte in range(256):
        crc = byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
        table.append(crc & 0xFFFF)
    return tuple(table)


_CRC_TABLE = _crc_table()


def crc16(data):
    """CRC-16/XMODEM (poly 0x1021, init 0), table-driven as the firmware's crc16()."""
    crc = 0
    for b in data:
        crc = _CRC_TABLE[((crc >> 8) ^ b) & 0xFF] ^ ((crc << 8) & 0xFFFF)
    return crc


def frame(payload):
    """Wrap a payload in the VESC framing; the firmware takes at most MAX_PAYLOAD bytes."""
    n = len(payload)
    if n == 0:
        raise CodecError('an empty payload cannot be framed')
    if n > MAX_PAYLOAD:
        raise CodecError('payload of %d bytes: the firmware takes at most %d (PACKET_MAX_PL_LEN)'
                         % (n, MAX_PAYLOAD))
    head = bytes((0x02, n)) if n <= 255 else bytes((0x03,)) + struct.pack('>H', n)
    return head + bytes(payload) + struct.pack('>H', crc16(payload)) + b'\x03'


_WAIT, _SKIP, _FRAME = 'wait', 'skip', 'frame'     # FrameDecoder._next actions


class FrameDecoder:
    """Streaming decoder: feed bytes, get complete payloads (firmware rules).

    A false start byte whose length field looks valid holds the decoder until
    that many bytes have arrived (as in the firmware); then it moves on one
    byte, so no valid frame is lost.
    """

    def __init__(self, max_payload=MAX_PAYLOAD):
        self.max_payload = max_payload
        self.buffer = bytearray()
        self.dropped = 0          # bytes skipped while resynchronising
        self.frames = 0

    def feed(self, data):
        """Add bytes; return the list of payloads completed by them."""
        self.buffer += data
        out = []
        while True:
            action, payload = self._next()
            if action == _WAIT:
                return out
            if action == _SKIP:
                del self.buffer[0]
                self.dropped += 1
            else:
                out.append(payload)

    def _next(self):
        """(_WAIT, None): need more bytes; (_SKIP, None): no frame starts at byte 0;
        (_FRAME, payload): a frame was taken off the buffer."""
        buf = self.buffer
        if not buf:
            return _WAIT, None
        start = buf[0]
        if start not in (2, 3, 4):
            return _SKIP, None
        n_len = start - 1
        if len(buf) < 1 + n_len:
            return _WAIT, None
        length = int.from_bytes(buf[1:1 + n_len], 'big')
        if length == 0 or length > self.max_payload or (start == 3 and length < 255) \
                or (start == 4 and length < 65536):
            return _SKIP, None
        total = 1 + n_len + length + 3
        if len(buf) < total:
            return _WAIT, None
        payload = bytes(buf[1 + n_len:1 + n_len + length])
        crc = int.from_bytes(buf[1 + n_len + length:total - 1], 'big')
        if buf[total - 1] != 3 or crc != crc16(payload):
            return _SKIP, None
        del buf[:total]
        self.frames += 1
        return _FRAME, payload


def _i32(value, scale=1.0):
    return struct.pack('>i', int(value * scale))


def set_rpm(erpm):
    """COMM_SET_RPM: electrical RPM, unscaled."""
    return bytes((COMM_SET_RPM,)) + _i32(erpm)


def set_current(amps):
    return bytes((COMM_SET_CURRENT,)) + _i32(amps, 1000.0)


def set_current_brake(amps):
    return bytes((COMM_SET_CURRENT_BRAKE,)) + _i32(amps, 1000.0)


def set_duty(duty):
    return bytes((COMM_SET_DUTY,)) + _i32(duty, 100000.0)


def alive():
    return bytes((COMM_ALIVE,))


def fw_version_request():
    return bytes((COMM_FW_VERSION,))


def get_values_request():
    return bytes((COMM_GET_VALUES,))


def get_values_selective_request(mask):
    return bytes((COMM_GET_VALUES_SELECTIVE,)) + struct.pack('>I', mask)


def forward_can(controller_id, inner):
    """COMM_FORWARD_CAN: run ``inner`` on the VESC with ``controller_id`` on the CAN bus."""
    if not 0 <= controller_id <= 255:
        raise CodecError('CAN id must be 0..255, got %r' % controller_id)
    return bytes((COMM_FORWARD_CAN, controller_id)) + bytes(inner)


# GET_VALUES fields in order: (name, struct format, divisor); mask bit = index.
VALUE_FIELDS = (
    ('temp_fet', 'h', 10.0), ('temp_motor', 'h', 10.0), ('avg_motor_current', 'i', 100.0),
    ('avg_input_current', 'i', 100.0), ('avg_id', 'i', 100.0), ('avg_iq', 'i', 100.0),
    ('duty_now', 'h', 1000.0), ('rpm', 'i', 1.0), ('v_in', 'h', 10.0), ('amp_hours', 'i', 10000.0),
    ('amp_hours_charged', 'i', 10000.0), ('watt_hours', 'i', 10000.0),
    ('watt_hours_charged', 'i', 10000.0), ('tachometer', 'i', 1.0), ('tachometer_abs', 'i', 1.0),
    ('fault_code', 'B', None), ('pid_pos', 'i', 1e6), ('controller_id', 'B', None),
    ('temp_mos', 'hhh', 10.0), ('vd', 'i', 1000.0), ('vq', 'i', 1000.0), ('status', 'B', None))


@dataclass
class Values:
    """Decoded COMM_GET_VALUES telemetry; absent trailing fields stay None."""

    temp_fet: float = None
    temp_motor: float = None
    avg_motor_current: float = None
    avg_input_current: float = None
    avg_id: float = None
    avg_iq: float = None
    duty_now: float = None
    rpm: float = None
    v_in: float = None
    amp_hours: float = None
    amp_hours_charged: float = None
    watt_hours: float = None
    watt_hours_charged: float = None
    tachometer: int = None
    tachometer_abs: int = None
    fault_code: int = None
    pid_pos: float = None
    controller_id: int = None
    temp_mos: tuple = None
    vd: float = None
    vq: float = None
    status: int = None

    @property
    def fault_name(self):
        return fault_name(self.fault_code)

    @property
    def has_timeout(self):
        """Status bit 0 (FW >= 5.03): the firmware's command time-out fired."""
        return None if self.status is None else bool(self.status & 1)


def fault_name(code):
    """Name of a mc_fault_code; unknown codes as UNKNOWN(n)."""
    if code is None:
        return None
    return FAULT_NAMES[code] if 0 <= code < len(FAULT_NAMES) else 'UNKNOWN(%d)' % code


def _decode_fields(data, mask):
    values = Values()
    pos = 0
    for bit, (name, fmt, div) in enumerate(VALUE_FIELDS):
        if not mask & (1 << bit):
            continue
        size = struct.calcsize('>' + fmt)
        if pos + size > len(data):
            break          # trailing fields absent on older firmware
        raw = struct.unpack_from('>' + fmt, data, pos)
        pos += size
        if div is None:
            value = raw[0]
        elif len(raw) > 1:
            value = tuple(r / div for r in raw)
        elif name in ('tachometer', 'tachometer_abs'):
            value = raw[0]
        else:
            value = raw[0] / div
        setattr(values, name, value)
    return values


def decode_values(payload):
    """COMM_GET_VALUES reply payload (73 bytes FW 5.00-5.02, 74 later) -> Values."""
    if not payload or payload[0] != COMM_GET_VALUES:
        raise CodecError('not a GET_VALUES reply')
    if len(payload) < 54:
        raise CodecError('GET_VALUES reply too short: %d bytes' % len(payload))
    return _decode_fields(payload[1:], 0xFFFFFFFF)


def decode_values_selective(payload):
    """COMM_GET_VALUES_SELECTIVE reply -> (mask, Values)."""
    if len(payload) < 5 or payload[0] != COMM_GET_VALUES_SELECTIVE:
        raise CodecError('not a GET_VALUES_SELECTIVE reply')
    mask = struct.unpack_from('>I', payload, 1)[0]
    return mask, _decode_fields(payload[5:], mask)


def encode_values(values, short=False):
    """Values -> a GET_VALUES reply payload (74 bytes, or 73 with ``short``: FW 5.00-5.02)."""
    out = bytearray((COMM_GET_VALUES,))
    fields = VALUE_FIELDS[:-1] if short else VALUE_FIELDS
    for name, fmt, div in fields:
        value = getattr(values, name)
        value = 0 if value is None else value
        if div is None or name in ('tachometer', 'tachometer_abs'):
            raw = (int(value),)
        elif len(fmt) > 1:
            raw = tuple(int(v * div) for v in (value or (0.0,) * len(fmt)))
        else:
            raw = (int(value * div),)
        out += struct.pack('>' + fmt, *raw)
    return bytes(out)


@dataclass
class FirmwareInfo:
    """Decoded COMM_FW_VERSION reply; fields newer than the firmware stay None."""

    major: int
    minor: int
    hw_name: str
    uuid: bytes
    pairing_done: int = None
    test_version: int = None
    hw_type: int = None
    custom_config_count: int = None
    extra: dict = field(default_factory=dict)

    @property
    def version(self):
        return '%d.%02d' % (self.major, self.minor)


def decode_fw_version(payload):
    """COMM_FW_VERSION reply -> FirmwareInfo (trailing fields read only when present)."""
    if len(payload) < 3 or payload[0] != COMM_FW_VERSION:
        raise CodecError('not a FW_VERSION reply')
    major, minor = payload[1], payload[2]
    end = payload.find(b'\x00', 3)
    if end < 0:
        raise CodecError('FW_VERSION reply: HW_NAME is not NUL-terminated')
    name = payload[3:end].decode('ascii', 'replace')
    rest = payload[end + 1:]
    info = FirmwareInfo(major, minor, name, bytes(rest[:12]))
    rest = rest[12:]
    for attr in ('pairing_done', 'test_version', 'hw_type', 'custom_config_count'):
        if rest:
            setattr(info, attr, rest[0])
            rest = rest[1:]
    for key in ('has_phase_filters', 'qml_hw', 'qml_app', 'nrf_flags'):
        if rest:
            info.extra[key] = rest[0]
            rest = rest[1:]
    return info


def encode_fw_version(major, minor, hw_name, uuid, hw_type=0):
    """A FW_VERSION reply as firmware 5.02+ sends it (for the emulator)."""
    return (bytes((COMM_FW_VERSION, major, minor)) + hw_name.encode('ascii') + b'\x00'
            + bytes(uuid[:12]).ljust(12, b'\x00') + bytes((0, 0, hw_type, 0)))
