#!/bin/bash
# A compacted tablet as a picture: its particles seen from the side (x-z) and from above (x-y),
# coloured by the intact bonds each one holds ("bonds [-]" of particles.vtp; any other point
# array with -array NAME). Reads the VTK XML that compactTablet and strengthTest write (appended,
# zlib-compressed) with python3's standard library, draws with gnuplot.
#   bench/plotTablet.sh compaction/0.148/particles.vtp tablet.png [-array NAME] [-title TEXT]
set -euo pipefail
usage() { sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; }
[ $# -ge 2 ] || { usage >&2; exit 1; }
vtp=$1 png=$2; shift 2
array="bonds [-]" title=""
while [ $# -gt 0 ]; do
  case "$1" in
    -array) array=$2; shift 2 ;;
    -title) title=$2; shift 2 ;;
    -help) usage; exit 0 ;;
    *) echo "plotTablet.sh: unknown option '$1' (valid: -array NAME, -title TEXT)" >&2; exit 1 ;;
  esac
done
[ -f "$vtp" ] || { echo "plotTablet.sh: no file $vtp" >&2; exit 1; }
data=$(mktemp)
trap 'rm -f "$data"' EXIT
python3 - "$vtp" "$array" > "$data" <<'EOF'
import re, struct, sys, zlib
path, wanted = sys.argv[1], sys.argv[2]
raw = open(path, 'rb').read()
start = raw.index(b'<AppendedData encoding="raw">')
head, blob = raw[:start].decode(), raw[raw.index(b'_', start) + 1:]
if 'header_type="UInt64"' not in head or 'vtkZLibDataCompressor' not in head:
    sys.exit('plotTablet.sh: expected UInt64 headers and zlib compression, as tabletsim writes')
kinds = {'Float64': 'd', 'Float32': 'f', 'Int32': 'i', 'Int64': 'q', 'UInt8': 'B'}
def array(tag):
    attrs = dict(re.findall(r'(\w+)="([^"]*)"', tag))
    off = int(attrs['offset'])
    n, block, last = struct.unpack_from('<QQQ', blob, off)
    sizes = struct.unpack_from('<%dQ' % n, blob, off + 24)
    pos, out = off + 24 + 8 * n, b''
    for s in sizes:
        out += zlib.decompress(blob[pos:pos + s]); pos += s
    k = kinds[attrs['type']]
    return struct.unpack('<%d%s' % (len(out) // struct.calcsize(k), k), out)
tags = re.findall(r'<DataArray[^>]*>', head)
named = {dict(re.findall(r'(\w+)="([^"]*)"', t)).get('Name'): t for t in tags}
points = next(t for t in tags if 'NumberOfComponents="3"' in t and head.index(t) > head.index('<Points>'))
if wanted not in named:
    sys.exit('plotTablet.sh: %s has no array "%s"; it has: %s' % (path, wanted, ', '.join(k for k in named if k)))
x, r, c = array(points), array(named['radius [m]']), array(named[wanted])
for i in range(len(r)):
    print(x[3 * i] * 1e3, x[3 * i + 1] * 1e3, x[3 * i + 2] * 1e3, r[i] * 1e3, c[i])
EOF
gnuplot <<EOF
set terminal pngcairo size 1200,560 noenhanced
set output '$png'
set multiplot layout 1,2 title '${title:-$vtp}'
set size ratio -1
set palette defined (0 'red', 2 'orange', 4 'yellow', 6 'green', 8 'blue')
set cblabel '$array'
set xlabel 'x [mm]'
set ylabel 'z [mm]'
set title 'side'
plot '$data' using 1:3:(\$4):5 with circles lc palette fs transparent solid 0.6 noborder notitle
set ylabel 'y [mm]'
set title 'from above'
plot '$data' using 1:2:(\$4):5 with circles lc palette fs transparent solid 0.6 noborder notitle
unset multiplot
EOF
echo "Wrote $png"
