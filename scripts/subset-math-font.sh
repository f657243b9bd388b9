#!/bin/sh
# Makes src/styles/fonts/qe-math.woff2, the site's math font: the characters its typesetter
# (src/tex/) writes, cut from Latin Modern Math 1.959 (GUST Font License, see
# src/styles/fonts/README.md), with its MATH table (script, fraction and radical placement,
# stretchy glyph variants), renamed "QE Math" as the licence asks of modified versions.
# Run by hand when the typesetter gains characters (tests/unit/math-font.test.ts says which are
# missing); the build does not run it. Needs fonttools and brotli for Python
# (Debian: apt-get install fonts-lmodern python3-fonttools python3-brotli).
set -eu
SRC="${1:-/usr/share/texmf/fonts/opentype/public/lm-math/latinmodern-math.otf}"
OUT="$(dirname "$0")/../src/styles/fonts/qe-math.woff2"
# ASCII and no-break space; ± · × ÷; Greek; the primes and dots; function application and invisible
# times; arrows; the operators of tex.ts; ⏟ for \underbrace; the letter styles of tex.ts (italic,
# capital sans-serif and double-struck, with ℎ ℂ ℍ ℕ ℙ ℚ ℝ ℤ) and the italic Greek that MathML's
# automatic italic maps single Greek letters to.
UNICODES="U+0020-007E,U+00A0,U+00B1,U+00B7,U+00D7,U+00F7,U+0391-03A9,U+03B1-03C9,U+03D1,U+03D5,U+03F5,\
U+2016,U+2026,U+2032-2034,U+203E,U+2061-2063,U+2190-2194,U+21A6,U+21D2,U+21D4,\
U+2202,U+2208,U+2212,U+2213,U+2218,U+221A,U+221E,U+2223,U+2225,U+2248,U+2260,U+2261,U+2264,U+2265,U+22A5,U+22C5,U+22EF,\
U+23DF,U+27E8,U+27E9,U+27F6,U+27FC,\
U+210E,U+2102,U+210D,U+2115,U+2119,U+211A,U+211D,U+2124,\
U+1D434-1D467,U+1D538-1D551,U+1D5A0-1D5B9,U+1D6E2-1D71B"
python3 -m fontTools.subset "$SRC" --unicodes="$UNICODES" --layout-features='' --flavor=woff2 \
  --name-IDs='*' --output-file="$OUT.tmp.woff2"
python3 - "$OUT.tmp.woff2" "$OUT" <<'PY'
import sys
from fontTools.ttLib import TTFont
font = TTFont(sys.argv[1])
names = font['name']
for record in names.names:
    if record.nameID in (1, 4, 16, 21): record.string = 'QE Math'
    elif record.nameID in (3,): record.string = 'QE Math (subset of Latin Modern Math 1.959)'
    elif record.nameID in (6, 20): record.string = 'QEMath-Regular'
font['CFF '].cff.fontNames = ['QEMath-Regular']
font.save(sys.argv[2])
PY
rm "$OUT.tmp.woff2"
ls -l "$OUT"
