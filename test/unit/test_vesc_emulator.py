"""The VESC chain on real pseudo-terminals: emulator, transport, drive logic.

Motor physics run on an injected clock the tests advance; only the serial
round trips themselves take (short) real time.
"""
import math
import os
import time

import numpy as np
import pytest

from omni_nav.core.kinematics import Kinematics, erpm_to_rad_s
from omni_nav.core.robot import load_robot
from omni_nav.vesc import codec
from omni_nav.vesc.drive import Endpoint, WheelCommander, WheelOdometry, wheel_speeds, wheel_states
from omni_nav.vesc.emulator import EmulatedBus, PtyVesc, VescModel
from omni_nav.vesc.transport import SerialTransport


class Clock:
    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t


def wait_for(condition, timeout_s=2.0):
    """Poll a condition that depends on serial I/O (bounded real time)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.002)
    return condition()


@pytest.fixture
def bus(tmp_path):
    clock = Clock()
    local = VescModel(controller_id=0, clock=clock)
    for cid in (1, 2, 3):
        local.peers[cid] = VescModel(controller_id=cid, clock=clock)
    pty = PtyVesc(local, str(tmp_path / 'vesc0'))
    states = []
    transport = SerialTransport(pty.path, on_state=lambda p, c, r: states.append(c)).start()
    assert wait_for(lambda: transport.connected)
    yield clock, local, pty, transport, states
    transport.stop()
    pty.close()


def test_model_motor_response_minimum_and_timeout():
    clock = Clock()
    m = VescModel(clock=clock, tau_s=0.05)
    m.handle(codec.set_rpm(5000))
    clock.t += 0.05
    m.advance()
    assert m.erpm == pytest.approx(5000 * (1 - math.exp(-1)), rel=1e-9)
    clock.t += 0.5
    m.advance()
    assert m.erpm == pytest.approx(5000, rel=1e-3)
    # 6 tachometer counts per electrical revolution.
    assert m.tach == pytest.approx(m.tach_abs)
    m.handle(codec.set_rpm(600))              # below min ERPM: brake
    clock.t += 0.5
    m.advance()
    assert abs(m.erpm) < 1.0 and m.mode == 'brake'
    m.handle(codec.set_rpm(3000))
    clock.t += 0.5
    m.advance()
    clock.t += 1.2                            # no command for > 1 s: released, coasting
    m.advance()
    assert m.timed_out and m.mode == 'release' and 0 < m.erpm < 3000
    assert codec.decode_values(m.handle(codec.get_values_request())[0]).has_timeout is None  # FW 5.02
    m5 = VescModel(clock=clock, fw=(5, 3))
    clock.t += 2.0
    assert codec.decode_values(m5.handle(codec.get_values_request())[0]).has_timeout


def test_tachometer_counts():
    clock = Clock()
    m = VescModel(clock=clock, tau_s=1e-4)
    m.handle(codec.set_rpm(6000))
    clock.t += 1.0
    values = codec.decode_values(m.handle(codec.get_values_request())[0])
    assert values.tachometer == pytest.approx(600, abs=1)     # 6000 ERPM * 1 s / 60 * 6


def test_commands_and_telemetry_over_the_pty(bus):
    clock, local, _pty, transport, _ = bus
    info = codec.decode_fw_version(transport.request(codec.fw_version_request(), codec.COMM_FW_VERSION))
    assert info.version == '5.02'
    assert transport.send(codec.set_rpm(4000))
    assert wait_for(lambda: local.target == 4000.0)
    clock.t += 1.0
    reply = transport.request(codec.get_values_request(), codec.COMM_GET_VALUES)
    values = codec.decode_values(reply)
    assert values.rpm == pytest.approx(4000, abs=2) and values.controller_id == 0


def test_can_forwarding_to_three_peers(bus):
    clock, local, _pty, transport, _ = bus
    for cid in (1, 2, 3):
        transport.send(codec.forward_can(cid, codec.set_rpm(1000 * (cid + 1))))
    assert wait_for(lambda: all(local.peers[c].target == 1000.0 * (c + 1) for c in (1, 2, 3)))
    assert local.target == 0.0
    clock.t += 1.0
    for cid in (1, 2, 3):
        reply = transport.request(codec.forward_can(cid, codec.get_values_request()), codec.COMM_GET_VALUES)
        values = codec.decode_values(reply)
        assert values.controller_id == cid
        assert values.rpm == pytest.approx(1000 * (cid + 1), abs=2)
    # A peer that is not on the bus does not answer.
    assert transport.request(codec.forward_can(9, codec.get_values_request()), codec.COMM_GET_VALUES,
                             timeout_s=0.05) is None


def test_unplug_and_replug_reconnects_within_a_second(bus):
    _clock, local, pty, transport, states = bus
    pty.unplug()
    assert wait_for(lambda: not transport.connected, 1.0)
    assert transport.send(codec.set_rpm(2000)) is False       # no exception while unplugged
    pty.plug()
    plugged = time.monotonic()
    assert wait_for(lambda: transport.connected, 1.5)
    assert time.monotonic() - plugged < 1.0
    assert states[-2:] == [False, True]
    assert transport.send(codec.set_rpm(2000))
    assert wait_for(lambda: local.target == 2000.0)


def test_corrupt_bytes_on_the_line_are_skipped(bus):
    _clock, local, pty, transport, _ = bus
    os.write(pty.master, b'\x02\x05garbage\xff\x03')          # noise towards the driver
    transport.send(codec.set_rpm(1500))
    assert wait_for(lambda: local.target == 1500.0)
    assert transport.request(codec.fw_version_request(), codec.COMM_FW_VERSION) is not None


def test_commander_streams_limits_and_stops(bus):
    clock, local, _pty, transport, _ = bus
    robot = load_robot('omni')
    endpoints = [Endpoint(transport)] + [Endpoint(transport, cid) for cid in (1, 2, 3)]
    cmd = WheelCommander(robot, endpoints, cmd_timeout_s=0.2)
    cmd.v_in = local.v_in
    models = [local] + [local.peers[c] for c in (1, 2, 3)]
    cmd.set_twist((0.5, 0.0, 0.0), now=0.0)
    sent = cmd.tick(now=0.01)
    assert wait_for(lambda: [m.target for m in models] == [float(int(round(e))) for e in sent])
    expected = Kinematics(robot).wheel_speeds((0.5, 0.0, 0.0)) * robot.motor.erpm_per_rad_s
    np.testing.assert_allclose(sent, expected, atol=0.5)
    # No cmd_vel for longer than the time-out: every wheel commanded to zero.
    zero = cmd.tick(now=0.25)
    assert np.all(zero == 0.0)
    assert wait_for(lambda: all(m.mode == 'brake' for m in models))
    # The e-stop latches zero until released.
    cmd.set_twist((0.5, 0.0, 0.0), now=1.0)
    cmd.set_estop(True)
    assert np.all(cmd.tick(now=1.01) == 0.0)
    cmd.set_twist((0.5, 0.0, 0.0), now=1.02)
    assert np.all(cmd.tick(now=1.03) == 0.0)
    cmd.set_estop(False)
    assert np.any(cmd.tick(now=1.04) != 0.0)
    # One wheel's VESC lost: zero on all four (three wheels cannot follow the twist), back after.
    cmd.set_lost([2])
    assert np.all(cmd.tick(now=1.045) == 0.0)
    cmd.set_lost([])
    assert np.all(cmd.tick(now=1.05) != 0.0)
    # Too fast: all wheels scaled by one factor, the direction kept.
    fast = cmd.erpm_for((5.0, 5.0, 0.0))
    assert np.max(np.abs(fast)) == pytest.approx(robot.max_wheel_rad_s * robot.motor.erpm_per_rad_s)
    # Below the VESC minimum: open-loop duty (default) or braked, and counted.
    before = cmd.below_min_count
    slow = cmd.erpm_for((0.02, 0.0, 0.0))
    assert np.all(np.abs(slow) < robot.motor.min_erpm)
    payloads = cmd.commands_for(slow)
    assert all(p[0] == codec.COMM_SET_DUTY for p in payloads) and cmd.below_min_count == before + 1
    cmd.set_twist((0.02, 0.0, 0.0), now=1.5)
    cmd.tick(now=1.51)
    # Wait until the duty commands (not the earlier SET_RPM ones) have arrived.
    assert wait_for(lambda: all(m.mode == 'rpm' and abs(m.target - w) <= 0.02 * abs(w) + 1.0
                                for m, w in zip(models, slow)))
    clock.t += 1.0
    for m, want in zip(models, slow):
        m.advance()
        assert m.erpm == pytest.approx(want, rel=0.02)     # duty x KV x v_in x pole pairs
    braking = WheelCommander(robot, endpoints, low_speed_mode='brake')
    assert all(p == codec.set_rpm(0) for p in braking.commands_for(slow))
    with pytest.raises(ValueError):
        cmd.set_twist((math.nan, 0.0, 0.0), now=2.0)


def test_wheel_odometry_from_telemetry():
    robot = load_robot('mecanum')
    kin = Kinematics(robot)
    odo = WheelOdometry(robot)
    erpm = kin.wheel_speeds((0.4, -0.2, 0.3)) * robot.motor.erpm_per_rad_s
    for _ in range(100):
        odo.update(erpm_to_rad_s(erpm, robot.motor), 0.01)
    np.testing.assert_allclose(odo.twist_body, (0.4, -0.2, 0.3), atol=1e-12)
    assert odo.pose.theta == pytest.approx(0.3)


def test_wheel_states_from_telemetry_and_a_silent_wheel():
    """ERPM -> rad/s through gear 5 and 7 pole pairs (60 * 5 * 7 / 2 pi = 334.2254 ERPM per wheel
    rad/s); tachometer counts (6 per electrical revolution) -> wheel angle; each with its sign."""
    motor = load_robot('omni').motor
    sign = np.asarray(motor.wheel_sign, dtype=float)
    erpm_per_rad_s = 60.0 * 5 * 7 / (2 * math.pi)
    counts_per_rad = 6.0 * erpm_per_rad_s / 60.0
    values = [codec.Values(rpm=erpm_per_rad_s * (i + 1), tachometer=counts_per_rad * 0.5 * (i + 1))
              for i in range(3)] + [None]
    position, velocity = wheel_states(values, motor)
    np.testing.assert_allclose(velocity[:3], np.array([1.0, 2.0, 3.0]) * sign[:3], rtol=1e-9)
    np.testing.assert_allclose(position[:3], np.array([0.5, 1.0, 1.5]) * sign[:3], rtol=1e-9)
    assert math.isnan(position[3]) and math.isnan(velocity[3])


def test_emulated_bus_wheels_follow_their_rpm_commands(tmp_path):
    clock = Clock()
    robot = load_robot('mecanum')
    bus = EmulatedBus(robot, str(tmp_path), 'ports', clock=clock)
    try:
        assert sorted(os.listdir(str(tmp_path))) == ['vesc0', 'vesc1', 'vesc2', 'vesc3']
        for i, model in enumerate(bus.models):
            model.handle(codec.set_rpm(1000.0 * (i + 1)))
        clock.t += 0.5                        # 10 motor time constants
        np.testing.assert_allclose(bus.wheel_speeds(), wheel_speeds([1000.0, 2000.0, 3000.0, 4000.0],
                                                                    robot.motor), rtol=1e-4)
    finally:
        bus.close()
    with pytest.raises(ValueError):
        EmulatedBus(robot, str(tmp_path), 'usb')
