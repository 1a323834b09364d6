"""The binary protocol between the driver and the rig's I/O board (no rclpy).

The board is a microcontroller with a quadrature encoder counter, two
pressure ADCs and a valve DAC. Every frame, in both directions:

    offset  size  field
    0       2     sync 0xA5 0x5A
    2       1     protocol version (1)
    3       1     type (below)
    4       2     sequence, per direction, wraps at 65536 (gaps = lost frames)
    6       2     payload length n
    8       n     payload (little endian)
    8+n     2     CRC-16/CCITT-FALSE over bytes 2 .. 8+n-1

Types and payloads:
    SAMPLE  0x01 board->host  uint32 sample counter, int32 encoder counts,
                              uint16 adc1, uint16 adc2, uint8 status flags
    COMMAND 0x02 host->board  uint16 dac, uint32 sample counter answered
    CONFIG  0x03 host->board  uint16 rate [Hz], uint16 watchdog [ms],
                              uint8 safe mode (0 hold: valve centred, 1 vent)
    SAFE    0x04 host->board  (empty) enter the safe state now (e-stop)
    HELLO   0x05 board->host  uint8 firmware protocol version, uint16 rate [Hz],
                              uint16 watchdog [ms], uint8 safe mode

Status flags of SAMPLE: bit 0 the board is in its safe state, bit 1 its
watchdog tripped (no valid command for the watchdog time), bit 2 e-stop,
bit 3 vent valve open. The board answers a bad CRC by discarding the frame;
the decoder here resynchronises on the next sync word.
"""

from __future__ import annotations

import binascii
import struct
from dataclasses import dataclass

SYNC = b'\xa5\x5a'
VERSION = 1
HEADER = struct.Struct('<2sBBHH')  # sync, version, type, sequence, length
CRC = struct.Struct('<H')
MAX_PAYLOAD = 64

SAMPLE, COMMAND, CONFIG, SAFE, HELLO = 0x01, 0x02, 0x03, 0x04, 0x05
PAYLOADS = {
    SAMPLE: struct.Struct('<IiHHB'),
    COMMAND: struct.Struct('<HI'),
    CONFIG: struct.Struct('<HHB'),
    SAFE: struct.Struct('<'),
    HELLO: struct.Struct('<BHHB'),
}
FLAG_SAFE, FLAG_WATCHDOG, FLAG_ESTOP, FLAG_VENT = 0x01, 0x02, 0x04, 0x08
SAFE_HOLD, SAFE_VENT = 0, 1


class ProtocolError(ValueError):
    pass


def crc16(data: bytes, crc: int = 0xFFFF) -> int:
    """CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF): 0x29B1 for b'123456789'.

    binascii's CRC-CCITT (XMODEM form) started at 0xFFFF is exactly this one,
    in C: ~0.2 us a frame against ~30 us for the same loop in Python."""
    return binascii.crc_hqx(data, crc)


def frame_size(frame_type: int) -> int:
    """Bytes of one frame on the wire: SAMPLE 23, COMMAND 16 (so 10 kHz needs
    230 kB/s up, 160 kB/s down: 3 Mbaud on a UART; 1 Mbaud carries 4.3 kHz)."""
    return HEADER.size + PAYLOADS[frame_type].size + CRC.size


@dataclass(frozen=True)
class Frame:
    type: int
    sequence: int
    fields: tuple


def encode(frame_type: int, sequence: int, *fields) -> bytes:
    try:
        payload = PAYLOADS[frame_type].pack(*fields)
    except KeyError:
        raise ProtocolError(f'unknown frame type {frame_type:#x}') from None
    except struct.error as exc:
        raise ProtocolError(
            f'fields {fields} do not fit frame type {frame_type:#x}: {exc}'
        ) from None
    body = HEADER.pack(SYNC, VERSION, frame_type, sequence & 0xFFFF, len(payload))[2:] + payload
    return SYNC + body + CRC.pack(crc16(body))


class Decoder:
    """Streaming decoder: feed bytes as they come, get whole frames back.

    Counts what it had to throw away: frames with a bad CRC, an unknown type
    or version, or a wrong length, and the bytes skipped to find sync again;
    and, per frame type, gaps in the sequence numbers (lost frames).
    """

    def __init__(self):
        self.buffer = bytearray()
        self.crc_errors = 0
        self.bad_frames = 0
        self.skipped_bytes = 0
        self.lost_frames = 0
        self._last_seq: dict[int, int] = {}

    def feed(self, data: bytes) -> list[Frame]:
        self.buffer += data
        out = []
        while True:
            start = self.buffer.find(SYNC)
            if start < 0:
                keep = 1 if self.buffer.endswith(SYNC[:1]) else 0
                self.skipped_bytes += len(self.buffer) - keep
                del self.buffer[: len(self.buffer) - keep]
                return out
            if start:
                self.skipped_bytes += start
                del self.buffer[:start]
            if len(self.buffer) < HEADER.size:
                return out
            _, version, ftype, seq, length = HEADER.unpack_from(self.buffer)
            if version != VERSION or ftype not in PAYLOADS or length != PAYLOADS[ftype].size:
                self.bad_frames += 1
                self.skipped_bytes += 1
                del self.buffer[:1]  # not a frame start: look for the next sync
                continue
            end = HEADER.size + length + CRC.size
            if len(self.buffer) < end:
                return out
            body = bytes(self.buffer[2 : HEADER.size + length])
            (crc,) = CRC.unpack_from(self.buffer, HEADER.size + length)
            if crc != crc16(body):
                self.crc_errors += 1
                self.skipped_bytes += 1
                del self.buffer[:1]
                continue
            fields = PAYLOADS[ftype].unpack_from(self.buffer, HEADER.size)
            del self.buffer[:end]
            last = self._last_seq.get(ftype)
            if last is not None:
                self.lost_frames += (seq - last - 1) & 0xFFFF
            self._last_seq[ftype] = seq
            out.append(Frame(ftype, seq, fields))
