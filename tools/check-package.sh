#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the .deb from a built tree (default build/) with cpack, unpacks it into a temporary root
# (nothing is installed on this machine) and checks it as a new user's machine would meet it:
# the unpacked programs run from a folder outside the source tree with LD_LIBRARY_PATH unset and
# find their example, meshes and run-time modules where they were installed; no file of the
# package names the source or the build tree; Depends names the run-time pieces shlibdeps cannot
# see; and the desktop file, the AppStream entry and the MIME entry pass their validators.
# Exits non-zero at the first failure.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
build=$(cd "${1:-build}" && pwd)
step_start=$(date +%s)
step() {
    local now; now=$(date +%s)
    echo "--- $1 ($((now - step_start)) s)"
    step_start=$now
}
fail() { echo "check-package: FAILED: $*" >&2; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
root=$tmp/root
work=$tmp/work
mkdir -p "$root" "$work"

# The package, from the built tree.
rm -f "$build"/gaitsym_*.deb
(cd "$build" && cpack -G DEB > "$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack"; }
deb=$(ls "$build"/gaitsym_*.deb)
dpkg-deb -x "$deb" "$root"
echo "package: $(basename "$deb"), $(du -k "$deb" | cut -f1) kB, $(find "$root" -type f | wc -l) files"
step "cpack and dpkg-deb -x"

# The control file: the run-time pieces dpkg-shlibdeps cannot see are in Depends.
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
echo "Suggests: $(dpkg-deb -f "$deb" Suggests)"
for p in libosmesa6 qt6-qpa-plugins libgl1-mesa-dri; do
    grep -Eq "(^|, )$p( |,|$)" <<<"$depends" || fail "Depends does not name $p"
done
# What must be in the package.
lib=$(dirname "$(find "$root/usr/lib" -name libgaitsym-render.so)")
for f in usr/bin/gaitsym usr/bin/gaitsym-gui \
         "${lib#"$root"/}"/libgaitsym-render.so "${lib#"$root"/}"/libgaitsym-mesh.so \
         "${lib#"$root"/}"/libgaitsym-mpi.so "${lib#"$root"/}"/libgaitsym-optimise.so \
         usr/share/gaitsym/examples/walker/hopper.xml usr/share/gaitsym/examples/walker/walker.xml \
         usr/share/gaitsym/examples/biped/Pelvis.obj usr/share/doc/gaitsym/README.md \
         usr/share/doc/gaitsym/copyright usr/share/doc/gaitsym/docs/cli.md \
         usr/share/man/man1/gaitsym.1 usr/share/man/man1/gaitsym-batch.1 \
         usr/share/man/man1/gaitsym-optimise.1 \
         usr/share/man/man1/gaitsym-gui.1 \
         usr/share/applications/org.gaitsym.GaitSym.desktop \
         usr/share/metainfo/org.gaitsym.GaitSym.metainfo.xml usr/share/mime/packages/gaitsym.xml \
         usr/share/icons/hicolor/scalable/apps/org.gaitsym.GaitSym.svg; do
    [ -e "$root/$f" ] || fail "the package has no /$f"
done
for size in 16 22 24 32 48 64 128 256 512; do
    [ -e "$root/usr/share/icons/hicolor/${size}x${size}/apps/org.gaitsym.GaitSym.png" ] ||
        fail "the package has no ${size}x${size} icon"
done
# The project's own examples only (the shared chimpanzee model is not the project's).
[ "$(find "$root/usr/share/gaitsym/examples" -mindepth 1 -maxdepth 1 -printf '%f\n' | sort |
      tr '\n' ' ')" = "biped walker " ] ||
    fail "the examples are not exactly biped/ and walker/"
if find "$root" \( -name '*.xml' -o -name '*.obj' \) -path '*chimpanzee*' | grep -q .; then
    fail "the shared chimpanzee model is packaged"
fi
step "control file and contents"

# No file names the source or the build tree; binaries are stripped and have no RPATH/RUNPATH.
for tree in "$src" "$build"; do
    if grep -rl --binary-files=text -F "$tree" "$root"; then
        fail "the files above contain the path $tree"
    fi
done
while IFS= read -r elf; do
    file -b "$elf" | grep -q "not stripped" && fail "$elf is not stripped"
    if readelf -d "$elf" | grep -E "RPATH|RUNPATH"; then fail "$elf has an RPATH or RUNPATH"; fi
done < <(find "$root" -type f -exec sh -c 'head -c 4 "$1" | grep -q ELF' _ {} \; -print)
step "no build or source paths, stripped, no RPATH"

# The programs, unpacked, from a working folder outside the source tree.
bin=$root/usr/bin
examples=$root/usr/share/gaitsym/examples
cd "$work"
run() {
    local name=$1; shift
    if ! env -u LD_LIBRARY_PATH "$@" > "$name.out" 2> "$name.err"; then
        cat "$name.out" "$name.err"; fail "$name: $*"
    fi
    echo "$name: $(tail -1 "$name.err" | cut -c1-150)"
}
# The bundled example, found where it was installed.
run example "$bin/gaitsym"
grep -q "Score: -0.66" example.err || fail "the bundled example's score is not the hopper's"
# A picture: the drawing module.
run snapshot "$bin/gaitsym" -ST 0.5 --snapshot 0.2 snapshot.png --size 320x240
file snapshot.png | grep -q "PNG image data, 320 x 240" || fail "snapshot.png is not a 320x240 PNG"
# A body whose mass properties come from a mesh (Density): the mesh module.
sed -e 's|Mass="30" MOI="0.6 0.3 0.6 0 0 0" Density="-1"|Mass="30" MOI="0.6 0.3 0.6 0 0 0" Density="1000" GraphicFile="Pelvis.obj"|' \
    "$examples/walker/walker.xml" > density.xml
grep -q 'GraphicFile="Pelvis.obj"' density.xml || fail "density.xml was not made"
run density "$bin/gaitsym" -c density.xml -g "$examples/biped" -ST 0.2
# A batch of two rows of a genome template made from the hopper.
sed -e 's|<BODY ID="Pelvis" Mass="30"|<BODY ID="Pelvis" Mass="[[g(0)]]"|' \
    "$examples/walker/hopper.xml" > template.xml
printf '30\n31\n' > population.tsv
run batch "$bin/gaitsym" batch -c template.xml --population population.tsv --out results.tsv \
    --jobs 2
[ "$(grep -vc '^#' results.tsv)" -eq 3 ] || { cat results.tsv; fail "results.tsv has not 2 rows"; }
if grep -v '^#' results.tsv | tail -n +2 | cut -f1 | grep -q nan; then
    cat results.tsv; fail "a batch row failed"
fi
# One generation of an optimisation of the same template: pagmo2 in the optimiser's module.
printf -- '-1\n1\n30 25 35 1\n' > start.txt
run optimise "$bin/gaitsym" optimise -c template.xml --genome start.txt --algorithm de \
    --population-size 5 --generations 1 --jobs 2 --output-dir run
[ "$(grep -vc '^#' run/convergence.tsv)" -eq 3 ] ||
    { cat run/convergence.tsv; fail "run/convergence.tsv has not generations 0 and 1"; }
[ -s run/best.xml ] && [ -s run/generation-0001.txt ] || fail "the optimisation wrote no best model"
# The desktop application under Xvfb.
run gui xvfb-run -a -s "-screen 0 1280x1024x24" "$bin/gaitsym-gui" --run-steps 100 \
    --screenshot gui.png --quit
file gui.png | grep -q "PNG image data" || fail "gaitsym-gui wrote no screenshot"
if [ -n "${GAITSYM_KEEP_SCREENSHOT:-}" ]; then cp gui.png snapshot.png "$GAITSYM_KEEP_SCREENSHOT"/; fi
env -u LD_LIBRARY_PATH -u DISPLAY -u WAYLAND_DISPLAY "$bin/gaitsym-gui" --help > gui-help.out ||
    fail "gaitsym-gui --help without a display"
cd "$src"
step "the unpacked programs"

# The validators.
desktop-file-validate "$root/usr/share/applications/org.gaitsym.GaitSym.desktop" ||
    fail "desktop-file-validate"
echo "desktop-file-validate: no errors"
metainfo=$root/usr/share/metainfo/org.gaitsym.GaitSym.metainfo.xml
if ! appstreamcli validate --no-net --pedantic "$metainfo" > "$tmp/appstream.log" 2>&1; then
    cat "$tmp/appstream.log"; fail "appstreamcli validate"
fi
echo "appstreamcli validate --no-net: $(tail -1 "$tmp/appstream.log")"
grep -E "^[IP]:" "$tmp/appstream.log" | sed 's/^/  /' || true
mime=$root/usr/share/mime/packages/gaitsym.xml
xmllint --noout "$mime" || fail "xmllint $mime"
mkdir -p "$tmp/mime/packages"
cp "$mime" /usr/share/mime/packages/freedesktop.org.xml "$tmp/mime/packages/"
# (It notes that the temporary folder is not in XDG_DATA_DIRS: that is the point.)
update-mime-database "$tmp/mime" > "$tmp/mime.log" 2>&1 || { cat "$tmp/mime.log"; fail "update-mime-database"; }
grep -q "application/x-gaitsym+xml" "$tmp/mime/types" || fail "the MIME type was not registered"
grep -q "GAITSYMODE application/x-gaitsym+xml" "$tmp/mime/XMLnamespaces" ||
    fail "the root-XML rule was not registered"
grep -q "application/x-gaitsym+xml application/xml" "$tmp/mime/subclasses" ||
    fail "the MIME type is not a sub-class of application/xml"
echo "shared-mime-info: xmllint and update-mime-database: no errors"
step "validators"
echo "check-package: all checks passed"
