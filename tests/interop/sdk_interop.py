#!/usr/bin/env python3
"""Interop check: the official ROBOTIS Python SDK (PyPI `dynamixel-sdk`, protocol 1.0) drives
`csbp servo-emulator --profile 2009` over its pseudo-terminal.

Usage: sdk_interop.py PTY_PATH. Exits 0 when every check holds, 1 with a message otherwise,
2 when the SDK cannot be imported (run scripts/install-interop.sh).

2009 wiring (configs/bodies/2009.toml): ids 1-7 RX-28 (1 head_pan 200..824, 2 head_tilt
300..724, 3/4 shoulder pitch 0..1023), ids 8-21 RX-64.
"""
import sys
import time

try:
    from dynamixel_sdk import COMM_RX_TIMEOUT, COMM_SUCCESS, GroupSyncWrite, PacketHandler, PortHandler
except ImportError as error:  # pragma: no cover - reported to the Rust test
    print(f"dynamixel_sdk not importable ({error}): run scripts/install-interop.sh", file=sys.stderr)
    sys.exit(2)

GOAL_POSITION = 30
MOVING_SPEED = 32
PRESENT_POSITION = 36
MOVING = 46
RANGE_ERROR = 0x08
ANGLE_LIMIT_ERROR = 0x02


def check(condition, message):
    if not condition:
        print(f"FAIL: {message}", file=sys.stderr)
        sys.exit(1)
    print(f"ok: {message}")


def main():
    if len(sys.argv) != 2:
        print("usage: sdk_interop.py PTY_PATH", file=sys.stderr)
        return 1
    port = PortHandler(sys.argv[1])
    packets = PacketHandler(1.0)
    check(port.openPort(), f"open {sys.argv[1]}")
    check(port.setBaudRate(1000000), "baud rate 1 000 000")

    # 1. Ping an RX-28 and read its model number (the SDK's ping also READs address 0, 2 bytes).
    model, result, error = packets.ping(port, 1)
    check(result == COMM_SUCCESS and error == 0, f"ping id 1: {packets.getTxRxResult(result)}")
    check(model == 28, f"id 1 is an RX-28 (model number {model})")
    model, result, _ = packets.ping(port, 8)
    check(result == COMM_SUCCESS and model == 64, f"id 8 is an RX-64 (model number {model})")
    _, result, _ = packets.ping(port, 100)
    check(result == COMM_RX_TIMEOUT, f"no servo 100: {packets.getTxRxResult(result)}")

    # 2. Goal position and moving speed by WRITE.
    result, error = packets.write2ByteTxRx(port, 3, MOVING_SPEED, 300)
    check(result == COMM_SUCCESS and error == 0, "write moving speed 300 to id 3")
    result, error = packets.write2ByteTxRx(port, 3, GOAL_POSITION, 700)
    check(result == COMM_SUCCESS and error == 0, "write goal position 700 to id 3")
    goal, result, _ = packets.read2ByteTxRx(port, 3, GOAL_POSITION)
    check(result == COMM_SUCCESS and goal == 700, f"id 3 goal reads back {goal}")

    # 3. A GroupSyncWrite of goal position + moving speed to three servos.
    goals = {1: (600, 200), 2: (400, 0), 4: (300, 250)}
    group = GroupSyncWrite(port, packets, GOAL_POSITION, 4)
    for dxl_id, (position, speed) in goals.items():
        data = [position & 0xFF, position >> 8, speed & 0xFF, speed >> 8]
        check(group.addParam(dxl_id, data), f"sync-write entry for id {dxl_id}")
    result = group.txPacket()
    check(result == COMM_SUCCESS, f"GroupSyncWrite sent: {packets.getTxRxResult(result)}")
    goals[3] = (700, 300)

    # 4. Present position after the move equals the goal.
    deadline = time.monotonic() + 5.0
    positions = {}
    while time.monotonic() < deadline:
        positions = {}
        for dxl_id in goals:
            value, result, error = packets.read2ByteTxRx(port, dxl_id, PRESENT_POSITION)
            if result == COMM_SUCCESS:
                positions[dxl_id] = value
        if all(positions.get(i) == goals[i][0] for i in goals):
            break
        time.sleep(0.05)
    for dxl_id, (position, _) in goals.items():
        check(positions.get(dxl_id) == position, f"id {dxl_id} reached {position} (present {positions.get(dxl_id)})")
        moving, result, _ = packets.read1ByteTxRx(port, dxl_id, MOVING)
        check(result == COMM_SUCCESS and moving == 0, f"id {dxl_id} no longer moving")

    # 5. Error bits: an out-of-range goal (range), a goal beyond the angle limit.
    result, error = packets.write2ByteTxRx(port, 1, GOAL_POSITION, 2000)
    check(result == COMM_SUCCESS and error & RANGE_ERROR, f"goal 2000 -> {packets.getRxPacketError(error)!r}")
    result, error = packets.write2ByteTxRx(port, 2, GOAL_POSITION, 900)
    check(result == COMM_SUCCESS and error & ANGLE_LIMIT_ERROR,
          f"head_tilt goal 900 beyond 724 -> {packets.getRxPacketError(error)!r}")
    goal, result, _ = packets.read2ByteTxRx(port, 1, GOAL_POSITION)
    check(result == COMM_SUCCESS and goal == 600, f"the refused goal left id 1 at {goal}")

    port.closePort()
    print("sdk interop: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
