# Shared by the end-to-end tests: sourced, not run.
#
#   e2e_init NAME          set E2E_NAME, E2E_ROOT (the repository), E2E_TMP (a scratch
#                          folder, removed on success, kept and printed on failure)
#   e2e_copy_cases         copy tutorials/shearBox (rigid, rigidSimpleFoam, periodic; without
#                          run output) into $E2E_TMP
#   e2e_rigid_case DIR END_TIME
#                          a copy of the copied shearBox/rigid at DIR that runs to END_TIME
#                          (system/testMode)
#   e2e_pass MESSAGE       print "PASS: NAME: MESSAGE", exit 0
#   e2e_fail MESSAGE       print "FAIL: NAME: MESSAGE", exit 1
#   e2e_need COMMAND...    fail unless every command exists
#   e2e_tracker            set E2E_TRACKER to this checkout's uncoupledFiberFoam (in the
#                          build folder, FIBERFOAM_BUILD_DIR or <repository>/build, whether
#                          installed or not), or fail
#   e2e_replace FILE OLD NEW [OLD NEW]...
#                          replace each OLD (found exactly once) by NEW in FILE, or fail
#   e2e_prepare DIR [WHAT] prepareShearBox (shearBoxFunctions, sourced by the test) in DIR,
#                          its output in DIR/log.prepare, or fail ("WHAT: preparing ...")
#   e2e_replace_fibers FILE TEXT
#                          the tutorial's fibre list (its 'fibers' dictionary, the last
#                          entry of the function object in FILE, system/fiberCloud)
#                          replaced by TEXT (another 'fibers' or a 'generate')
#   e2e_manual_decomposition DIR NPROCS SEED BX BY BZ
#                          a 'manual' decomposition of the 10 x 10 x 10 shear box in DIR:
#                          blocks of BX x BY x BZ cells, each on a processor drawn at random
#                          (seed SEED), so that the subdomains are neither convex nor
#                          connected and meet at edges and corners
set -euo pipefail

E2E_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export FIBERFOAM_ROOT="$E2E_ROOT"
# OpenFOAM's environment (WM_PROJECT_DIR) for foamDictionary and the solvers.
# shellcheck source=/dev/null
. "$E2E_ROOT/tools/foam-env.sh"

e2e_init() {
    E2E_NAME="$1"
    E2E_TMP="$(mktemp -d "${TMPDIR:-/tmp}/fiberfoam-e2e-$E2E_NAME.XXXXXX")"
    E2E_START=$SECONDS
}

e2e_copy_cases() {
    local src="$E2E_ROOT/tutorials/shearBox"
    mkdir -p "$E2E_TMP/shearBox"
    cp "$src/shearBoxFunctions" "$E2E_TMP/shearBox/"
    cp -r "$src/tools" "$E2E_TMP/shearBox/"
    local c
    for c in rigid rigidSimpleFoam periodic; do
        mkdir -p "$E2E_TMP/shearBox/$c"
        (cd "$src/$c" && tar cf - --exclude=polyMesh --exclude=testMode --exclude=output \
            Allrun Allclean 0.orig constant system $( [ -d validation ] && echo validation )) \
            | (cd "$E2E_TMP/shearBox/$c" && tar xf -)
    done
}

e2e_rigid_case() {
    cp -r "$E2E_TMP/shearBox/rigid" "$1"
    printf 'endTime %s;\n' "$2" > "$1/system/testMode"
}

# e2e_pass MESSAGE: the test passed; its files are removed (kept with E2E_KEEP=1)
e2e_pass() {
    echo "PASS: $E2E_NAME: $* ($((SECONDS - E2E_START)) s)"
    [ -n "${E2E_KEEP:-}" ] || rm -rf "$E2E_TMP" || echo "(could not remove all of $E2E_TMP)"
    exit 0
}

e2e_fail() {
    echo "FAIL: $E2E_NAME: $* ($((SECONDS - E2E_START)) s; files kept in $E2E_TMP)"
    exit 1
}

e2e_need() {
    local c
    for c in "$@"; do
        command -v "$c" >/dev/null 2>&1 || e2e_fail "'$c' not found (tools/install-dependencies.sh)"
    done
}

e2e_tracker() {
    E2E_TRACKER="${FIBERFOAM_BUILD_DIR:-$E2E_ROOT/build}/uncoupledFiberFoam"
    [ -x "$E2E_TRACKER" ] || e2e_fail "no $E2E_TRACKER: build it with tools/build-adapter.sh"
}

e2e_replace() {
    python3 - "$@" <<'PY' || e2e_fail "cannot edit $1"
import sys
path, pairs = sys.argv[1], sys.argv[2:]
text = open(path).read()
for old, new in zip(pairs[::2], pairs[1::2]):
    if text.count(old) != 1:
        sys.exit(f"'{old}' found {text.count(old)} times in {path}")
    text = text.replace(old, new)
open(path, "w").write(text)
PY
}

# e2e_add_entry FILE ENTRY: ENTRY (e.g. "flow frozen;") added to the tutorial's
# fibre function object in FILE (its system/fiberCloud), after its rhoInf line.
e2e_add_entry() {
    e2e_replace "$1" "    rhoInf          \$density;"$'\n' \
        "    rhoInf          \$density;"$'\n'"    $2"$'\n'
}

e2e_replace_fibers() {
    python3 - "$1" "$2" <<'PY' || e2e_fail "cannot replace the fibres of $1"
import sys
path, text = sys.argv[1], sys.argv[2]
t = open(path).read()
i = t.index("    fibers\n")
open(path, "w").write(t[:i] + "    " + text.strip() + "\n}\n")
PY
}

e2e_prepare() {
    local what="${2:+$2: }"
    (cd "$1" && prepareShearBox > log.prepare 2>&1) \
        || e2e_fail "${what}preparing the case failed (log in $1/log.prepare)"
}

# e2e_pvbatch LOG SCRIPT [ARGS...]: xvfb-run -a pvbatch, output to LOG, exit code as
# pvbatch's. Two xvfb-run started at the same moment can pick the same display; the
# loser stops with "bad X server connection". On a loaded machine the same display
# (:99, the first -a tries) was refused three times in a row, 2 s apart: so a retry
# takes a display of its own at random (100 to 999) and waits longer each time
# (5 tries).
e2e_pvbatch() {
    local log="$1"
    shift
    local try rc=1 display=(-a)
    for try in 1 2 3 4 5; do
        set +e
        xvfb-run "${display[@]}" pvbatch "$@" > "$log" 2>&1
        rc=$?
        set -e
        [ "$rc" -ne 0 ] && grep -qE "bad X server connection|Server is already active|Xvfb failed to start" "$log" || break
        echo "(X display taken by another process: retrying pvbatch)"
        sleep $((2 * try))
        display=(-n $((100 + RANDOM % 900)))
    done
    return "$rc"
}

e2e_manual_decomposition() {
    local dir="$1" n="$2"
    python3 - "$dir/constant/cellDecomposition" "$n" "$3" "$4" "$5" "$6" <<'PY' \
        || e2e_fail "cannot write the manual decomposition of $dir"
import random, sys
path, n, seed, bx, by, bz = sys.argv[1], *map(int, sys.argv[2:])
rng = random.Random(seed)
owner, ranks = {}, []
# blockMesh numbers the cells x fastest, then y, then z; one draw per cell, the
# block taking its first cell's
for k in range(10):
    for j in range(10):
        for i in range(10):
            ranks.append(owner.setdefault((i // bx, j // by, k // bz), rng.randrange(n)))
if sorted(set(ranks)) != list(range(n)):
    sys.exit(f"a processor without cells: {sorted(set(ranks))}")
with open(path, "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class labelList; object cellDecomposition; }\n")
    f.write(f"{len(ranks)}\n(\n" + "\n".join(map(str, ranks)) + "\n)\n")
PY
    cat > "$dir/system/decomposeParDict" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains $n;
method          manual;
coeffs          { dataFile "cellDecomposition"; }
EOD
}
