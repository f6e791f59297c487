"""Figures in the PDF as their PNGs' own streams: which PNGs qualify, that the stream is the
PNG's image data unchanged, and that a PDF reader draws the PNG's pixels from it."""

from __future__ import annotations

import io
import shutil
import subprocess

import numpy as np
import pytest
from PIL import Image

from quick_figures import one_pixel_png
from suspctl.reporting import document as d
from suspctl.reporting import pdf
from suspctl.reporting.pdf_png import rgb_png


def _picture(mode: str = "RGB") -> np.ndarray:
    """240 × 160 pixels: red, green and blue bands over a grey ramp (every PNG row filter
    has something to do)."""
    y, x = np.mgrid[0:160, 0:240]
    rgb = np.stack([(x * 255 // 239), (y * 255 // 159), np.full_like(x, 128)], axis=-1)
    rgb[:40, :80] = [255, 0, 0]
    rgb[:40, 80:160] = [0, 255, 0]
    rgb[:40, 160:] = [0, 0, 255]
    rgb = rgb.astype(np.uint8)
    return rgb if mode == "RGB" else np.dstack([rgb, np.full(rgb.shape[:2], 255, np.uint8)])


def _png(pixels: np.ndarray) -> bytes:
    out = io.BytesIO()
    Image.fromarray(pixels).save(out, format="png")
    return out.getvalue()


def _pdf(png: bytes) -> bytes:
    doc = d.Document("figure")
    doc.add(d.Figure("figures/f.png", "a figure"))
    return pdf.render_pdf(doc, {"figures/f.png": png})


def test_an_rgb_png_is_read_and_others_are_not():
    png = _png(_picture())
    read = rgb_png(png)
    assert (read.width, read.height) == (240, 160)
    import zlib

    assert len(zlib.decompress(read.idat)) == 160 * (1 + 3 * 240)
    assert rgb_png(_png(_picture("RGBA"))) is None
    assert rgb_png(one_pixel_png()) is None  # grey
    broken = bytearray(png)
    broken[40] ^= 0xFF  # inside IHDR or the first IDAT: its checksum fails
    assert rgb_png(bytes(broken)) is None
    assert rgb_png(b"GIF89a") is None


def test_the_pdf_holds_the_png_stream_unchanged_or_reportlabs_own():
    png = _png(_picture())
    out = _pdf(png)
    assert rgb_png(png).idat in out
    assert b"/Predictor 15" in out and b"/Columns 240" in out
    rgba = _png(_picture("RGBA"))
    other = _pdf(rgba)  # drawn by reportlab's Image: decoded and compressed again
    assert rgb_png(png).idat not in other and b"/Predictor" not in other


@pytest.mark.skipif(shutil.which("pdftoppm") is None, reason="needs poppler's pdftoppm")
def test_a_pdf_reader_draws_the_pngs_pixels(tmp_path):
    """The page rendered at the figure's own resolution holds the picture: the three bands
    and the ramp beneath them, to a level or two of the reader's resampling."""
    (tmp_path / "f.pdf").write_bytes(_pdf(_png(_picture())))
    subprocess.run(["pdftoppm", "-r", "200", "-png", "-singlefile", str(tmp_path / "f.pdf"),
                    str(tmp_path / "page")], check=True)
    page = np.asarray(Image.open(tmp_path / "page.png").convert("RGB")).astype(int)
    red = np.all(page == [255, 0, 0], axis=-1)
    rows, cols = np.nonzero(red)
    top, left = rows.min(), cols.min()
    scale = (cols.max() - left + 1) / 80  # pixels of the page per pixel of the picture
    picture = _picture().astype(int)
    for y, x in [(20, 40), (20, 120), (20, 200), (100, 20), (100, 230), (150, 120)]:
        at = page[top + int((y + 0.5) * scale), left + int((x + 0.5) * scale)]
        assert np.abs(at - picture[y, x]).max() <= 3, (y, x, at, picture[y, x])
