#!/usr/bin/env python3
"""RideLab: makes the two fonts the page ships (assets/fonts/) from egui's default fonts.

egui's `default_fonts` embed Ubuntu Light (362 kB) and Hack (309 kB) whole: Cyrillic, Vietnamese,
box drawing, Powerline, ... A subset to the characters a RideLab page can show is a third of that.

    pip install fonttools            # once
    scripts/subset-fonts.py          # rewrites assets/fonts/*.ttf

Ubuntu Light (proportional text, then the monospace fallback): Latin-1, Latin Extended-A (names
in file names), Greek, general punctuation, super- and subscripts, the euro sign, letterlike
symbols and number forms, what it has of arrows, operators and shapes (little), U+FFFD.
Both without TrueType hinting instructions (egui's rasteriser autohints them).
Hack (monospace: figures, parameter names; then the proportional fallback): Latin-1, Greek,
general punctuation, super- and subscripts, arrows, mathematical operators, a few shapes (egui's
replacement glyph U+25FB), plus every other non-ASCII character in the program's text
(src/**/*.rs outside comments). Anything else is drawn by eframe with the browser's fonts.
tests/fonts.rs checks that both families cover every character of the program's text.

Licences: Ubuntu Font Licence 1.0 (a subset is a Modified Version that is not Substantially
Changed, clause 2c: it keeps the name and appends "derivative RideLab"); Hack: MIT, with the
Bitstream Vera licence for its Vera-derived glyphs (a modified font must not be named "Bitstream"
or "Vera": "Hack" is neither). The name tables (copyright, licence) are kept in the files; the
licence texts are beside them in assets/fonts/.
"""
import glob
import os
import re
import sys

from fontTools import subset
from fontTools.ttLib import TTFont

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "assets", "fonts")

COMMON = ["U+0020-007E", "U+00A0-00FF", "U+0370-03FF", "U+2000-206F", "U+2070-209F", "U+20AC"]
UBUNTU = COMMON + ["U+0100-017F", "U+2100-218F", "U+2190-21FF", "U+2200-22FF", "U+25A0-25FF", "U+FFFD"]
# Ubuntu Light has no arrows, few operators and shapes: Hack supplies them to both families.
HACK = COMMON + ["U+2190-2199", "U+21D0-21D5", "U+2200-22FF", "U+25A0-25A1", "U+25B2-25BC", "U+25CB", "U+25CF",
                 "U+25FB"]


def egui_fonts_dir():
    """epaint_default_fonts' fonts/ in the cargo registry, at the version in Cargo.lock."""
    lock = open(os.path.join(ROOT, "Cargo.lock"), encoding="utf-8").read()
    m = re.search(r'name = "epaint_default_fonts"\nversion = "([^"]+)"', lock)
    if not m:
        sys.exit("subset-fonts: no epaint_default_fonts in Cargo.lock")
    home = os.environ.get("CARGO_HOME", os.path.expanduser("~/.cargo"))
    found = glob.glob(os.path.join(home, "registry/src/*/epaint_default_fonts-" + m.group(1), "fonts"))
    if not found:
        sys.exit("subset-fonts: epaint_default_fonts %s not in the registry: run `cargo fetch`" % m.group(1))
    return found[0]


def program_text_chars():
    """Every non-ASCII character of src/**/*.rs outside `//` comment lines (the rule of tests/fonts.rs)."""
    chars = set()
    for path in glob.glob(os.path.join(ROOT, "src", "**", "*.rs"), recursive=True):
        for line in open(path, encoding="utf-8"):
            if not line.lstrip().startswith("//"):
                chars.update(c for c in line if ord(c) > 0x7E)
    return sorted(chars)


def parse(ranges):
    out = set()
    for r in ranges:
        lo, _, hi = r[2:].partition("-")
        out.update(range(int(lo, 16), int(hi or lo, 16) + 1))
    return out


def rename(font, family, typographic, full, postscript):
    """Family / full / PostScript / typographic family names on every platform."""
    for rec in font["name"].names:
        new = {1: family, 4: full, 6: postscript, 16: typographic}.get(rec.nameID)
        if new:
            rec.string = new
    # The unique ID (3) must differ from the original's.
    for rec in font["name"].names:
        if rec.nameID == 3:
            rec.string = full + "; subset for RideLab"


def make(src, dst, unicodes, names=None):
    options = subset.Options()
    options.name_IDs = ["*"]
    options.name_languages = ["*"]
    options.drop_tables += ["hdmx", "VDMX", "TTFA"]
    # No TrueType hinting (glyph programs, fpgm, prep, cvt): egui's rasteriser (skrifa, hinting
    # engine AutoFallback) hints a font without instructions with its autohinter, and the
    # instructions were 106 kB of the two subsets (229 kB -> 123 kB).
    options.hinting = False
    font = TTFont(src)
    sub = subset.Subsetter(options)
    sub.populate(unicodes=sorted(unicodes))
    sub.subset(font)
    if names:
        rename(font, *names)
    font.save(dst)
    print("subset-fonts: %s: %d -> %d bytes, %d characters" % (
        os.path.basename(dst), os.path.getsize(src), os.path.getsize(dst), len(font.getBestCmap())))


def main():
    src = egui_fonts_dir()
    extra = {ord(c) for c in program_text_chars()}
    os.makedirs(OUT, exist_ok=True)
    make(os.path.join(src, "Ubuntu-Light.ttf"), os.path.join(OUT, "UbuntuDerivativeRideLab-Light.ttf"),
         parse(UBUNTU) | extra,
         ("Ubuntu Light derivative RideLab", "Ubuntu derivative RideLab", "Ubuntu Light derivative RideLab",
          "UbuntuderivativeRideLab-Light"))
    make(os.path.join(src, "Hack-Regular.ttf"), os.path.join(OUT, "Hack-Regular-subset.ttf"), parse(HACK) | extra)


if __name__ == "__main__":
    main()
