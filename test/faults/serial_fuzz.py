"""Fuzzed serial bytes for the fault matrix: the real codec and the real transport on a pty.

:func:`fuzz` feeds the firmware-rule FrameDecoder 10^6 random bytes in random chunks, then
valid frames between corrupted frames and noise, then sprays the noise down a real
pseudo-terminal at a running SerialTransport and asks the emulated VESC behind it for its
firmware version.  It returns (exceptions raised, valid frames sent, valid frames decoded);
a transport that lost its link or got no reply after the noise counts as one exception.
"""
import os
import tempfile
import time

from omni_nav.vesc import codec
from omni_nav.vesc.emulator import PtyVesc, VescModel
from omni_nav.vesc.transport import SerialTransport

RANDOM_BYTES = 10 ** 6
FRAMES = 5000


def feed_in_chunks(decoder, data, rng):
    out, i = [], 0
    while i < len(data):
        n = rng.randint(1, 300)
        out += decoder.feed(data[i:i + n])
        i += n
    return out


def corrupted(payload, rng):
    raw = bytearray(codec.frame(payload))
    raw[rng.randrange(len(raw))] ^= 1 << rng.randrange(8)
    return bytes(raw)


def through_a_pty(noise):
    """Noise down a pty towards a live transport, then one request: does it still answer?"""
    with tempfile.TemporaryDirectory() as folder:
        vesc = PtyVesc(VescModel(), os.path.join(folder, 'vesc0'))
        transport = SerialTransport(vesc.path).start()
        try:
            end = time.monotonic() + 5.0
            while not transport.connected and time.monotonic() < end:
                time.sleep(0.01)
            os.write(vesc.master, noise)
            reply = transport.request(codec.fw_version_request(), codec.COMM_FW_VERSION, 1.0)
            return transport.connected and reply is not None
        finally:
            transport.stop()
            vesc.close()


def fuzz(rng):
    crashes = 0
    noise = bytes(rng.getrandbits(8) for _ in range(RANDOM_BYTES))
    try:
        feed_in_chunks(codec.FrameDecoder(), noise, rng)
    except Exception:             # noqa: BLE001 - counted: the matrix's measurement
        crashes += 1
    payloads = [bytes([codec.COMM_SET_RPM] + [rng.getrandbits(8) for _ in range(4)]) for _ in range(FRAMES)]
    stream = b''.join(corrupted(p, rng) + noise[k * 7:k * 7 + rng.randint(0, 40)] + codec.frame(p)
                      for k, p in enumerate(payloads))
    decoder = codec.FrameDecoder()
    try:
        got = feed_in_chunks(decoder, stream + bytes(codec.MAX_PAYLOAD + 6), rng)
    except Exception:             # noqa: BLE001
        crashes += 1
        got = []
    remaining = list(got)
    decoded = 0
    for p in payloads:            # in order: each valid payload found after the previous one
        if p in remaining:
            del remaining[:remaining.index(p) + 1]
            decoded += 1
    if not through_a_pty(noise[:100000]):
        crashes += 1
    return crashes, len(payloads), decoded
