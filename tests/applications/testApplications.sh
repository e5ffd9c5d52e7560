#!/usr/bin/env bash
# The applications end to end: options, -listEffects, one-line case errors with a non-zero exit before any
# work, and the hydrostaticTank2D tutorial through its Allrun (generator, solver, a .pvd indexing every time).
# Usage: testApplications.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
fails=0
check() {   # check NAME CONDITION...
    local name=$1; shift
    if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fails=$((fails + 1)); fi
}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$bin/sluice" -help >"$work/help" 2>&1
check "sluice -help documents -case, -threads, -listEffects" \
    grep -q -- "-case DIR" "$work/help" && grep -q -- "-threads N" "$work/help" && grep -q -- "-listEffects" "$work/help"
"$bin/sluice" -listEffects >"$work/effects"
for e in gravity laminarViscosity fixedWalls periodic densityFilter freeSurfaceReinitialisation; do
    check "-listEffects lists $e" grep -q "^$e " "$work/effects"
done
"$bin/sluice" -bogus >/dev/null 2>"$work/err"; rc=$?
check "an unknown option exits non-zero with one line" test $rc -ne 0 -a "$(wc -l <"$work/err")" -eq 1

# A case error: one line naming file, line and key, non-zero exit, no time directory written.
cp -r "$src/tutorials/hydrostaticTank2D" "$work/bad"
"$bin/sluiceParticles" -case "$work/bad" >/dev/null
sed -i 's/^kernel:.*/kernel: { type: wendland, hOverDx: 1.3 }/' "$work/bad/system/sphSchemes"
"$bin/sluice" -case "$work/bad" >"$work/out" 2>"$work/err"; rc=$?
check "a bad kernel type exits non-zero" test $rc -ne 0
check "the error is one line naming file, line, key and the valid types" \
    grep -qx "error: system/sphSchemes:3: key 'kernel.type': unknown type 'wendland'; valid types: wendlandC2, cubicSpline" "$work/err"
check "no time directory is written after a case error" test "$(ls -d "$work"/bad/[1-9]* 2>/dev/null | wc -l)" -eq 0

sed -i 's/^dx:.*/dx: -0.01/' "$work/bad/system/particleDict"
"$bin/sluiceParticles" -case "$work/bad" >/dev/null 2>"$work/err"; rc=$?
check "a negative spacing is refused by sluiceParticles" \
    test $rc -ne 0 -a "$(cat "$work/err")" = "error: system/particleDict:2: key 'dx': must be positive, got -0.01"

# The tutorial through Allrun, shortened; Allrun finds etc/ two levels up, as in the repository.
mkdir -p "$work/tutorials"
ln -s "$src/etc" "$work/etc"
cp -r "$src/tutorials/hydrostaticTank2D" "$work/tutorials/tank"
tank=$work/tutorials/tank
sed -i 's/^endTime:.*/endTime: 2/' "$tank/system/controlDict"
(cd "$tank" && SLUICE_BUILD="$(dirname "$bin")" ./Allrun >/dev/null 2>&1); rc=$?
check "Allrun succeeds" test $rc -eq 0
check "Allrun writes log.sluiceParticles and log.sluice" test -s "$tank/log.sluiceParticles" -a -s "$tank/log.sluice"
check "the log lists the effects that run" grep -q "gravity .*g = \[0, -1\]" "$tank/log.sluice"
check "particles.pvd indexes every written time" \
    test "$(grep -c '<DataSet' "$tank/particles.pvd")" -eq "$(ls -d "$tank"/[0-9]* | wc -l)"
pvdFilesExist() {
    local f
    for f in $(sed -n 's/.*file="\([^"]*\)".*/\1/p' "$tank/particles.pvd"); do
        [ -s "$tank/$f" ] && grep -q 'Name="pressure"' "$tank/$f" && grep -q 'Name="velocity"' "$tank/$f" || return 1
    done
}
check "every file the .pvd lists exists and holds pressure and velocity" pvdFilesExist
(cd "$tank" && ./Allclean)
check "Allclean removes the run's output" test ! -e "$tank/0" -a ! -e "$tank/particles.pvd" -a ! -e "$tank/log.sluice"

[ $fails -eq 0 ] || { echo "$fails check(s) failed"; exit 1; }
