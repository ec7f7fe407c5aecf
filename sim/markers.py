"""ArUco marker textures: PNGs drawn with cv2.aruco (shipped for catalog ids, cached for the rest)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import cv2
import numpy as np


ASSETS = Path(__file__).resolve().parent / "assets"
SHIPPED = ASSETS / "markers"
QUAD_OBJ = ASSETS / "marker_quad.obj"

CELL_PX = 16         # texture pixels per marker cell
MARGIN_CELLS = 1     # white quiet zone around the black border, in cells


def dictionary(name: str):
    """The cv2.aruco predefined dictionary called `name` (e.g. "DICT_4X4_250"); ValueError if unknown."""
    code = getattr(cv2.aruco, name, None)
    if not isinstance(code, int):
        raise ValueError(f"unknown ArUco dictionary {name!r}")
    return cv2.aruco.getPredefinedDictionary(code)


def cells(dict_name: str) -> int:
    """Cells across a marker including its one-cell black border (6 for 4x4 dictionaries)."""
    return dictionary(dict_name).markerSize + 2


def quad_scale(dict_name: str) -> float:
    """Texture quad side divided by the marker's black-square side (the white margin makes it > 1)."""
    n = cells(dict_name)
    return (n + 2 * MARGIN_CELLS) / n


def marker_image(marker_id: int, dict_name: str = "DICT_4X4_250") -> np.ndarray:
    """The marker as a grey image with its white margin: (n + 2 margin) cells of CELL_PX pixels a side."""
    n = cells(dict_name)
    marker = cv2.aruco.generateImageMarker(dictionary(dict_name), int(marker_id), n * CELL_PX, borderBits=1)
    pad = MARGIN_CELLS * CELL_PX
    return cv2.copyMakeBorder(marker, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=255)


def _write(path: Path, data: bytes) -> None:
    """Write `data` to `path` via a temporary sibling and a rename, so a reader never sees half a PNG."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        mask = os.umask(0o022)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)  # the mode an ordinary open() would give, not mkstemp's 0600
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _file_name(marker_id: int, dict_name: str) -> str:
    return f"{dict_name.lower()}_{int(marker_id):03d}.png"


def cache_dir() -> Path:
    """Where textures for ids the repository does not ship are written ($TIDYPLAN_CACHE or a temp dir)."""
    root = os.environ.get("TIDYPLAN_CACHE") or os.path.join(tempfile.gettempdir(), "tidyplan-cache")
    return Path(root) / "markers"


def marker_png(marker_id: int, dict_name: str = "DICT_4X4_250") -> Path:
    """Path of the marker's texture PNG: the shipped file if there is one, else a cached one made now."""
    shipped = SHIPPED / _file_name(marker_id, dict_name)
    if shipped.is_file():
        return shipped
    path = cache_dir() / _file_name(marker_id, dict_name)
    if not path.is_file():
        ok, data = cv2.imencode(".png", marker_image(marker_id, dict_name))
        if not ok:
            raise RuntimeError(f"OpenCV could not encode marker {marker_id}")
        _write(path, data.tobytes())
    return path


def write_shipped(ids, dict_name: str = "DICT_4X4_250") -> list[Path]:
    """(Re)write the shipped PNGs for `ids` into sim/assets/markers; returns their paths."""
    out = []
    for marker_id in ids:
        ok, data = cv2.imencode(".png", marker_image(marker_id, dict_name))
        path = SHIPPED / _file_name(marker_id, dict_name)
        _write(path, data.tobytes())
        out.append(path)
    return out


if __name__ == "__main__":  # python -m sim.markers: regenerate the shipped textures from the catalog
    from .catalog import load_catalog

    cat = load_catalog()
    paths = write_shipped(sorted(c.marker_id for c in cat.classes.values()), cat.dictionary)
    print(f"wrote {len(paths)} marker PNGs to {SHIPPED}")
