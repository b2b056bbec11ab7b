"""An animated PNG of a replay (``quadlab replay FILE --video PATH``).

MuJoCo's offscreen renderer draws the model at the replayed poses (``MUJOCO_GL=egl`` by default,
software Mesa where there is no GPU); the frames are written as APNG with zlib only, so no image
library is needed. Browsers and most viewers play APNG; a plain PNG viewer shows the first frame.
"""
from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path
from typing import Any

import numpy as np

FPS = 10
WIDTH, HEIGHT = 480, 320


def _chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def write_apng(frames: list[np.ndarray], path: str | os.PathLike, fps: int = FPS) -> None:
    """Write RGB frames (each (h, w, 3) uint8) as an animated PNG, looping forever."""
    h, w, _ = frames[0].shape
    out = [b"\x89PNG\r\n\x1a\n", _chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)),
           _chunk(b"acTL", struct.pack(">II", len(frames), 0))]
    seq = 0
    for i, frame in enumerate(frames):
        out.append(_chunk(b"fcTL", struct.pack(">IIIIIHHBB", seq, w, h, 0, 0, 1, fps, 0, 0)))
        seq += 1
        raw = zlib.compress(b"".join(b"\x00" + row.tobytes() for row in frame), 6)
        if i == 0:
            out.append(_chunk(b"IDAT", raw))
        else:
            out.append(_chunk(b"fdAT", struct.pack(">I", seq) + raw))
            seq += 1
    out.append(_chunk(b"IEND", b""))
    Path(path).write_bytes(b"".join(out))


def write_video(doc: Any, options: dict[str, Any], sens: np.ndarray, path: str | os.PathLike) -> int:
    """Render the replay whose sensor rows are ``sens`` (one per plan sample) at FPS; returns frames."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    import mujoco

    from quadlab.engine.inputs import validate
    from quadlab.physics.replay import build, check_options, planned_motion

    d = validate(doc)
    opts, _ = check_options(options)
    motion = planned_motion(d)
    model, data, *_ = build(d, motion, opts)
    step = max(1, int(round(1.0 / (FPS * d.dt))))
    frames = []
    with mujoco.Renderer(model, HEIGHT, WIDTH) as renderer:
        cam = mujoco.MjvCamera()
        cam.distance, cam.elevation, cam.azimuth = 3.0, -20.0, 120.0
        for j in range(0, len(sens), step):
            data.qpos[:3] = sens[j, 0:3]
            data.qpos[3:7] = sens[j, 3:7]
            data.qpos[7:] = sens[j, 68:76]
            mujoco.mj_forward(model, data)
            cam.lookat[:] = sens[j, 0:3]
            renderer.update_scene(data, cam)
            frames.append(renderer.render().copy())
    write_apng(frames, path)
    return len(frames)
