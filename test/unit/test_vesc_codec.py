"""VESC codec against the reference's golden frames, plus property tests."""
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from omni_nav.vesc import codec

H = bytes.fromhex

GOLDEN = [
    (codec.fw_version_request(), '02 01 00 00 00 03'),
    (codec.get_values_request(), '02 01 04 40 84 03'),
    (codec.alive(), '02 01 1E F3 FF 03'),
    (bytes((codec.COMM_REBOOT,)), '02 01 1D C3 9C 03'),
    (codec.set_rpm(1000), '02 05 08 00 00 03 E8 2B 58 03'),
    (codec.set_rpm(-1000), '02 05 08 FF FF FC 18 43 78 03'),
    (codec.set_duty(0.10), '02 05 05 00 00 27 10 AE 17 03'),
    (codec.set_current(2.5), '02 05 06 00 00 09 C4 EE D5 03'),
    (codec.set_current_brake(3.0), '02 05 07 00 00 0B B8 9D FD 03'),
    (bytes((codec.COMM_SET_POS,)) + struct.pack('>i', 90000000), '02 05 09 05 5D 4A 80 7B 29 03'),
    (codec.forward_can(1, codec.get_values_request()), '02 03 22 01 04 9B 13 03'),
    (codec.forward_can(2, codec.set_rpm(1000)), '02 07 22 02 08 00 00 03 E8 AE 0D 03'),
    (codec.get_values_selective_request(0x0020A180), '02 05 32 00 20 A1 80 71 6C 03'),
]

VALUES_FRAME = H(
    '02 4A 04 01 60 01 18 00 00 04 D2 00 00 02 37 FF FF FF F4 00 00 04 B0 00 FA 00 00 1B 58 00 F4 '
    '00 00 30 39 00 00 00 0A 00 00 75 30 00 00 00 14 00 01 86 A0 00 01 D4 C0 00 00 00 00 00 01 01 '
    '5E 01 5F 01 60 00 00 00 64 00 00 07 D0 00 2E AD 03')


def test_crc_check_value():
    assert codec.crc16(b'123456789') == 0x31C3


@pytest.mark.parametrize('payload,expected', GOLDEN)
def test_golden_frames(payload, expected):
    assert codec.frame(payload) == H(expected)
    assert codec.FrameDecoder().feed(H(expected)) == [payload]


def test_get_values_test_vector():
    payloads = codec.FrameDecoder().feed(VALUES_FRAME)
    assert len(payloads) == 1 and len(payloads[0]) == 74
    v = codec.decode_values(payloads[0])
    assert (v.temp_fet, v.temp_motor) == (35.2, 28.0)
    assert (v.avg_motor_current, v.avg_input_current, v.avg_id, v.avg_iq) == (12.34, 5.67, -0.12, 12.0)
    assert (v.duty_now, v.rpm, v.v_in) == (0.25, 7000, 24.4)
    assert (v.amp_hours, v.amp_hours_charged, v.watt_hours, v.watt_hours_charged) == \
        (1.2345, 0.001, 3.0, 0.002)
    assert (v.tachometer, v.tachometer_abs, v.fault_code, v.pid_pos, v.controller_id) == \
        (100000, 120000, 0, 0.0, 1)
    assert v.temp_mos == (35.0, 35.1, 35.2)
    assert (v.vd, v.vq, v.status, v.has_timeout, v.fault_name) == (0.1, 2.0, 0, False, 'NONE')
    assert codec.frame(codec.encode_values(v)) == VALUES_FRAME


def test_fw5_short_reply_has_no_status():
    v = codec.decode_values(codec.FrameDecoder().feed(VALUES_FRAME)[0])
    short = codec.encode_values(v, short=True)
    assert len(short) == 73 and len(codec.frame(short)) == 78
    back = codec.decode_values(short)
    assert back.status is None and back.has_timeout is None and back.vq == 2.0


def test_selective_reply():
    mask = (1 << 7) | (1 << 8) | (1 << 13) | (1 << 15) | (1 << 21)
    payload = bytes((50,)) + struct.pack('>I', mask) + struct.pack('>ihiBB', -3000, 245, 77, 4, 1)
    got_mask, v = codec.decode_values_selective(payload)
    assert got_mask == mask
    assert (v.rpm, v.v_in, v.tachometer) == (-3000, 24.5, 77)
    assert (v.fault_name, v.has_timeout) == ('ABS_OVER_CURRENT', True)
    assert v.temp_fet is None


def test_fw_version_decoding():
    reply = codec.encode_fw_version(5, 2, 'FSESC 6.7', b'\x01' * 12)
    info = codec.decode_fw_version(reply)
    assert (info.version, info.hw_name, info.uuid, info.hw_type) == ('5.02', 'FSESC 6.7', b'\x01' * 12, 0)
    old = bytes((0, 5, 0)) + b'HW\x00' + bytes(12) + bytes((0, 0))
    info = codec.decode_fw_version(old)
    assert info.version == '5.00' and info.hw_type is None
    with pytest.raises(codec.CodecError):
        codec.decode_fw_version(bytes((0, 5, 0)) + b'no terminator')


def test_fault_names():
    assert codec.fault_name(0) == 'NONE' and codec.fault_name(33) == 'ABS_OVERSPEED'
    assert codec.fault_name(99) == 'UNKNOWN(99)'


def test_long_frames_and_firmware_rejections():
    payload = bytes(range(256)) * 2
    framed = codec.frame(payload[:300])
    assert framed[0] == 3 and codec.FrameDecoder().feed(framed) == [payload[:300]]
    # A 0x03 frame whose length would fit a short frame is invalid.
    bad = b'\x03\x00\x05' + codec.set_rpm(1)[:5] + struct.pack('>H', codec.crc16(codec.set_rpm(1))) + b'\x03'
    assert codec.FrameDecoder().feed(bad) == []
    # Length 0 and length above PACKET_MAX_PL_LEN are invalid.
    assert codec.FrameDecoder().feed(b'\x02\x00\x00\x00\x03') == []
    too_long = b'\x03' + struct.pack('>H', 600) + bytes(600) + struct.pack('>H', codec.crc16(bytes(600))) + b'\x03'
    assert codec.FrameDecoder().feed(too_long) == []
    assert codec.FrameDecoder().feed(codec.frame(bytes(512))) == [bytes(512)]
    with pytest.raises(codec.CodecError):
        codec.frame(b'')
    with pytest.raises(codec.CodecError, match='at most 512'):      # the firmware would drop it
        codec.frame(bytes(513))


def test_split_delivery():
    data = b''.join(codec.frame(p) for p, _ in GOLDEN)
    dec = codec.FrameDecoder()
    got = []
    for i in range(0, len(data), 3):
        got += dec.feed(data[i:i + 3])
    assert got == [p for p, _ in GOLDEN]


FLUSH = bytes(codec.MAX_PAYLOAD + 6)     # enough idle bytes to reject any false start


@settings(max_examples=300, deadline=None)
@given(st.binary(max_size=2000))
def test_random_bytes_never_raise_nor_yield_bad_frames(noise):
    dec = codec.FrameDecoder()
    for payload in dec.feed(noise) + dec.feed(FLUSH):
        # Whatever comes out is a payload whose frame carries a matching CRC.
        assert codec.frame(payload) in noise


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(st.binary(max_size=60), st.binary(min_size=1, max_size=300)), min_size=1,
                max_size=6), st.binary(max_size=60))
def test_frames_embedded_in_noise_are_all_recovered(chunks, tail):
    stream = b''.join(noise + codec.frame(p) for noise, p in chunks) + tail
    dec = codec.FrameDecoder()
    got = dec.feed(stream) + dec.feed(FLUSH)
    expected = [p for _, p in chunks]
    # Every embedded frame comes out, in order (noise may add frames only if it holds a valid one).
    it = iter(got)
    assert all(any(p == g for g in it) for p in expected)


@settings(max_examples=200, deadline=None)
@given(st.binary(min_size=1, max_size=600), st.integers(0, 10000), st.integers(0, 7))
def test_corrupted_frames_are_rejected(payload, where, bit):
    framed = bytearray(codec.frame(payload))
    i = where % len(framed)
    framed[i] ^= 1 << bit
    got = codec.FrameDecoder().feed(bytes(framed) + FLUSH)
    assert payload not in got or bytes(framed) == codec.frame(payload)


@given(st.integers(-2 ** 31, 2 ** 31 - 1))
def test_set_rpm_round_trip(erpm):
    payload = codec.FrameDecoder().feed(codec.frame(codec.set_rpm(erpm)))[0]
    assert struct.unpack('>i', payload[1:])[0] == erpm


def test_a_late_reply_is_not_credited_to_another_wheel():
    from omni_nav.vesc.drive import Endpoint
    port = object()
    usb, can_1, can_2 = Endpoint(port), Endpoint(port, 1), Endpoint(port, 2)
    behind = {1, 2}
    assert can_1.owns(codec.Values(controller_id=1), behind)
    assert not can_1.owns(codec.Values(controller_id=2), behind)     # wheel 2's reply, late
    assert not usb.owns(codec.Values(controller_id=1), behind)       # a CAN wheel's, late
    assert usb.owns(codec.Values(controller_id=0), behind)
    assert can_2.owns(codec.Values(), behind)                        # no controller_id sent: taken
    reply = codec.decode_values(codec.encode_values(codec.Values(controller_id=2, v_in=24.0)))
    assert reply.controller_id == 2 and can_2.owns(reply, behind) and not can_1.owns(reply, behind)
