"""A PNG figure in a PDF as it stands: an 8-bit RGB, non-interlaced PNG's image data (its
IDAT chunks) are a zlib stream of rows, each led by its PNG filter byte, which is what a
PDF image stream with ``/FlateDecode`` and ``/DecodeParms << /Predictor 15 >>`` holds
(PDF 1.7, 7.4.4.4). reportlab would decode the PNG, hash the raw pixels and compress them
again (about 60 % of a report's PDF time, for a larger file); any other PNG (grey, with
alpha, interlaced: the one-pixel stand-ins of the tests) still goes through reportlab's
own Image."""

from __future__ import annotations

import hashlib
import io
import struct
import zlib
from dataclasses import dataclass

from reportlab.pdfbase import pdfdoc
from reportlab.platypus import Flowable, Image

_SIGNATURE = b"\x89PNG\r\n\x1a\n"
_RGB = 2
"""The PNG colour type of RGB without alpha."""


@dataclass(frozen=True)
class RgbPng:
    """What a PDF needs of an RGB PNG: its size (pixels) and its zlib stream."""

    width: int
    height: int
    idat: bytes


def rgb_png(png: bytes) -> RgbPng | None:
    """The PNG's size and image data when it is 8-bit RGB and not interlaced (and its
    chunks' checksums hold), else None."""
    if not png.startswith(_SIGNATURE):
        return None
    pos, header, data = len(_SIGNATURE), None, []
    while pos + 8 <= len(png):
        length, kind = struct.unpack(">I4s", png[pos:pos + 8])
        body = png[pos + 8:pos + 8 + length]
        crc = png[pos + 8 + length:pos + 12 + length]
        if len(body) < length or len(crc) < 4 or struct.unpack(">I", crc)[0] != zlib.crc32(
                kind + body):
            return None
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            data.append(body)
        elif kind == b"IEND":
            break
        pos += 12 + length
    if header is None or not data:
        return None
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour != _RGB or interlace != 0:
        return None
    return RgbPng(width, height, b"".join(data))


class _PngXObject(pdfdoc.PDFImageXObject):
    """The image XObject of an :class:`RgbPng`, its stream the PNG's own."""

    def __init__(self, name: str, png: RgbPng):
        super().__init__(name)
        self.width, self.height, self.streamContent = png.width, png.height, png.idat

    def format(self, document):
        stream = pdfdoc.PDFStream(content=self.streamContent)
        stream.dictionary.dict.update({
            "Type": pdfdoc.PDFName("XObject"), "Subtype": pdfdoc.PDFName("Image"),
            "Width": self.width, "Height": self.height, "BitsPerComponent": 8,
            "ColorSpace": pdfdoc.PDFName("DeviceRGB"),
            "Filter": pdfdoc.PDFName("FlateDecode"),  # a name, as DecodeParms is no array
            "DecodeParms": pdfdoc.PDFDictionary({"Predictor": 15, "Colors": 3,
                                                 "BitsPerComponent": 8,
                                                 "Columns": self.width}),
            "Length": len(self.streamContent)})
        return stream.format(document)


class PngImage(Flowable):
    """A figure drawn from an :class:`RgbPng` at drawWidth × drawHeight (pt), with the
    attributes of reportlab's Image that the report's figure block reads."""

    def __init__(self, png: RgbPng):
        super().__init__()
        self.png = png
        self.imageWidth, self.imageHeight = png.width, png.height
        self.drawWidth, self.drawHeight = float(png.width), float(png.height)
        self.name = hashlib.md5(png.idat).hexdigest()

    def wrap(self, aW, aH):
        return self.drawWidth, self.drawHeight

    def draw(self):
        """What ``Canvas.drawImage`` does, with our XObject (one per distinct image)."""
        canv, doc = self.canv, self.canv._doc
        registered = doc.getXObjectName(self.name)
        if registered not in doc.idToObject:
            image = _PngXObject(self.name, self.png)
            canv._setXObjects(image)
            doc.Reference(image, registered)
            doc.addForm(self.name, image)
        canv._currentPageHasImages = 1
        canv.saveState()
        canv.scale(self.drawWidth, self.drawHeight)
        canv._code.append(f"/{registered} Do")
        canv.restoreState()
        canv._formsinuse.append(self.name)


def figure_image(png: bytes) -> Flowable:
    """The flowable of a figure's PNG: as it stands when :func:`rgb_png` reads it, else
    reportlab's Image."""
    rgb = rgb_png(png)
    return PngImage(rgb) if rgb is not None else Image(io.BytesIO(png))
