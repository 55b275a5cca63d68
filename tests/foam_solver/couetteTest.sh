# Shared by the tests of cases/couetteViscometer (tests/foam_solver/couette*.sh), which
# source it (bash) after setting src (the case) and work (their folder). Not a test.
#   skip, fail          exit 77 (ctest SKIP_RETURN_CODE) or 1, with the reason
#   couetteTestSetUp T  skips unless the OpenFOAM tools T are installed and this build's
#                       libwetgranViscosityModels.so is there (ctest passes WETGRAN_LIBDIR,
#                       never another checkout's); sources cases/foamEnvironment.sh
#   couetteTestCopy     a fresh copy of the case in $work/case, made the current folder
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }

couetteTestSetUp()
{
    local tool
    for tool in "$@"; do
        command -v "$tool" > /dev/null || skip "OpenFOAM ($*) not installed: apt-get install openfoam"
    done
    # OpenFOAM's environment and the library, as the cases find them; the copies of the
    # case find cases/foamEnvironment.sh through WETGRAN_SOURCE_DIR.
    export WETGRAN_SOURCE_DIR=${WETGRAN_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
    # shellcheck disable=SC1091
    . "$WETGRAN_SOURCE_DIR/cases/foamEnvironment.sh"
    [ -n "${WETGRAN_LIBDIR:-}" ] && wetgranFoamLibrary 2> /dev/null \
        || skip "libwetgranViscosityModels.so not built (configure with -DWETGRAN_OPENFOAM=ON)"
}

couetteTestCopy()
{
    rm -rf "$work" && mkdir -p "$work" && cp -r "$src" "$work/case" || fail "cannot copy the case to $work"
    cd "$work/case" && ./Allclean
}
