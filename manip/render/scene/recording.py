"""Record MeshCat commands in-process and write them into one self-contained HTML page.

A ``meshcat.Visualizer`` sends each command through its window's ``send(command)``; the
:class:`Recorder` here is such a window that keeps the lowered commands instead of sending them
to a server. :func:`scene_html` packs the commands with msgpack (one message per command, as
the MeshCat server would send them over its websocket), gzips the stream, base64-encodes it into
the page next to the viewer that the ``meshcat`` package ships (``viewer/dist/main.min.js``,
inlined) and replays it in the browser through ``viewer.handle_command_bytearray``. The page
loads nothing: no server, no network, no other file.

The stream is gzip-compressed (the Panda's mesh buffers shrink from 6.9 MB to 2.3 MB) and
inflated in the browser by ``DecompressionStream`` (Chrome 80, Firefox 113, Safari 16.4 and
later); ``compress=False`` writes it uncompressed for older browsers.
"""

from __future__ import annotations

import base64
import gzip
import html
import struct
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import umsgpack

from manip.errors import InvalidInput

#: The viewer script inside the ``meshcat`` package.
VIEWER_SCRIPT = ("viewer", "dist", "main.min.js")


class Recorder:
    """A MeshCat window that records commands (``send(command)``) instead of sending them.

    Every ``uuid`` a command carries is replaced by a short deterministic one (``m1``, ``m2``,
    …): meshcat-python draws ``uuid.uuid1()`` values, which hold the machine's MAC address and
    the time, so two exports of the same scene would otherwise differ.

    Attributes:
        commands: The lowered commands (plain dicts, ready for msgpack), in order.
    """

    def __init__(self) -> None:
        self.commands: list[dict[str, Any]] = []
        self._uuids: dict[str, str] = {}

    def send(self, command: Any) -> None:
        """Record one command (a meshcat command object with ``lower()``, or a lowered dict)."""
        data = command.lower() if hasattr(command, "lower") else dict(command)
        self.commands.append(self._rename(data))

    def _rename(self, data: dict[str, Any]) -> dict[str, Any]:
        found: list[str] = []
        _collect_uuids(data, found)
        for value in found:
            if value not in self._uuids:
                self._uuids[value] = f"m{len(self._uuids) + 1}"
        return _replace_uuids(data, self._uuids) if found else data


def _collect_uuids(obj: Any, found: list[str]) -> None:
    if isinstance(obj, dict):
        for key, value in obj.items():
            if key == "uuid" and isinstance(value, str):
                found.append(value)
            elif isinstance(value, (dict, list)):
                _collect_uuids(value, found)
    elif isinstance(obj, list):
        for value in obj:
            if isinstance(value, (dict, list)):
                _collect_uuids(value, found)


def _replace_uuids(obj: Any, names: Mapping[str, str]) -> Any:
    if isinstance(obj, dict):
        return {k: _replace_uuids(v, names) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_replace_uuids(v, names) for v in obj]
    if isinstance(obj, str) and len(obj) == 36:
        return names.get(obj, obj)
    return obj


class Lowered:
    """A recorded command wrapped back into an object with ``lower()`` (for a live viewer)."""

    __slots__ = ("data",)

    def __init__(self, data: dict[str, Any]) -> None:
        self.data = data

    def lower(self) -> dict[str, Any]:
        return self.data


def pack_commands(commands: Iterable[Mapping[str, Any]]) -> bytes:
    """The command stream: for each command a little-endian uint32 length and its msgpack."""
    parts = []
    for command in commands:
        blob = umsgpack.packb(command)
        parts.append(struct.pack("<I", len(blob)))
        parts.append(blob)
    return b"".join(parts)


def unpack_commands(stream: bytes) -> list[Any]:
    """Inverse of :func:`pack_commands` (for tests and inspection)."""
    out, offset = [], 0
    while offset < len(stream):
        (n,) = struct.unpack_from("<I", stream, offset)
        offset += 4
        out.append(umsgpack.unpackb(stream[offset : offset + n]))
        offset += n
    return out


def viewer_script() -> str:
    """The MeshCat viewer bundle shipped by the ``meshcat`` package (≈ 0.85 MB).

    Raises:
        InvalidInput: the installed meshcat has no viewer bundle, or the bundle cannot be
            inlined in a ``<script>`` element.
    """
    import meshcat

    path = Path(meshcat.__file__).parent.joinpath(*VIEWER_SCRIPT)
    if not path.is_file():
        raise InvalidInput(f"the installed meshcat package has no viewer bundle at {path}")
    text = path.read_text(encoding="utf-8")
    if "</script" in text.lower():
        raise InvalidInput(f"{path}: the viewer bundle contains '</script' and cannot be inlined")
    return text


_PAGE = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="manip {version} (MeshCat viewer inlined)">
<title>{title}</title>
<style>
  html, body {{ margin: 0; height: 100%; overflow: hidden; background: #e9edf2; }}
  #meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}
  #manip-info {{ position: absolute; left: 10px; top: 10px; max-width: min(520px, 40vw);
    padding: 6px 10px; font: 12px/1.35 -apple-system, "Segoe UI", "DejaVu Sans", Helvetica,
    Arial, sans-serif; color: #1d2433; background: rgba(255, 255, 255, 0.88);
    border-radius: 6px; box-shadow: 0 1px 3px rgba(0, 0, 0, 0.15); }}
  #manip-info summary {{ font-size: 14px; font-weight: 600; cursor: pointer; }}
  #manip-info ul {{ margin: 4px 0 0; padding-left: 16px; }}
  #manip-info .bar {{ height: 9px; width: 200px; border-radius: 2px; margin: 3px 0 1px; }}
  #manip-info .ticks {{ display: flex; justify-content: space-between; width: 200px;
    font-size: 11px; color: #5b6475; }}
  #manip-info .hint {{ color: #5b6475; font-size: 11px; margin-top: 4px; }}
  #manip-error {{ position: absolute; left: 12px; bottom: 12px; color: #9c1c1c;
    font: 14px sans-serif; }}
</style>
</head>
<body>
<div id="meshcat-pane"></div>
<details id="manip-info" open>{info}</details>
<div id="manip-error"></div>
<script>
{viewer}
</script>
<script type="application/octet-stream" id="manip-scene-data" data-encoding="{encoding}"
 data-commands="{count}">
{payload}
</script>
<script>
(function () {{
  "use strict";
  const viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
  window.manipViewer = viewer;
  const element = document.getElementById("manip-scene-data");
  async function stream() {{
    const text = atob(element.textContent.replace(/\\s+/g, ""));
    const raw = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) raw[i] = text.charCodeAt(i);
    if (element.dataset.encoding !== "gzip") return raw;
    if (typeof DecompressionStream === "undefined") {{
      throw new Error("this browser has no DecompressionStream: open the scene in a current " +
                      "Chrome, Firefox or Safari, or export it with compress=False");
    }}
    const inflated = new Blob([raw]).stream().pipeThrough(new DecompressionStream("gzip"));
    return new Uint8Array(await new Response(inflated).arrayBuffer());
  }}
  window.manipSceneReady = stream().then(function (data) {{
    const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
    let offset = 0, count = 0;
    while (offset < data.length) {{
      const n = view.getUint32(offset, true);
      offset += 4;
      viewer.handle_command_bytearray(data.slice(offset, offset + n));
      offset += n;
      count++;
    }}
    document.body.dataset.scene = "ready";
    return count;
  }}).catch(function (error) {{
    document.body.dataset.scene = "failed";
    document.getElementById("manip-error").textContent = "manip scene: " + error.message;
    console.error("manip scene: " + error.message);
    return -1;
  }});
}})();
</script>
</body>
</html>
"""


def scene_html(
    commands: Sequence[Mapping[str, Any]],
    *,
    title: str,
    info_html: str,
    compress: bool = True,
) -> str:
    """The self-contained HTML page that replays ``commands`` in the MeshCat viewer.

    Args:
        commands: Lowered MeshCat commands (see :class:`Recorder`).
        title: The page title (plain text; escaped here).
        info_html: The overlay's inner HTML (already escaped by the caller).
        compress: Gzip the command stream (inflated by the browser's ``DecompressionStream``).

    Returns:
        The page's text.
    """
    from manip.version import __version__

    stream = pack_commands(commands)
    if compress:
        stream = gzip.compress(stream, compresslevel=6, mtime=0)
    payload = base64.b64encode(stream).decode("ascii")
    lines = "\n".join(payload[i : i + 2000] for i in range(0, len(payload), 2000))
    return _PAGE.format(
        version=__version__,
        title=html.escape(title),
        info=info_html,
        viewer=viewer_script(),
        encoding="gzip" if compress else "none",
        count=len(commands),
        payload=lines,
    )


def read_scene_commands(text: str) -> list[Any]:
    """The commands stored in a page written by :func:`scene_html` (for tests and inspection).

    Raises:
        InvalidInput: the text is not such a page.
    """
    start = text.find('id="manip-scene-data"')
    if start < 0:
        raise InvalidInput("not a manip scene page (no manip-scene-data element)")
    head_end = text.index(">", start)
    head = text[start:head_end]
    body = text[head_end + 1 : text.index("</script>", head_end)]
    stream = base64.b64decode("".join(body.split()))
    if 'data-encoding="gzip"' in head:
        stream = gzip.decompress(stream)
    return unpack_commands(stream)
