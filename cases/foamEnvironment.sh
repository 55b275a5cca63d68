# The OpenFOAM environment of every case and foam test, in one place: sourced (bash)
# by cases/couetteViscometer/caseFunctions, cases/coreBoxFilling/Allrun and its
# scripts, and tests/foam_solver/*.sh. Not a case file. A case copied out of the
# checkout (as the tests do) finds this file through WETGRAN_SOURCE_DIR.
#
# Sourcing sets
#   WM_PROJECT_DIR, FOAM_ETC  Debian's OpenFOAM v1912: WM_PROJECT_DIR is the one that
#                             matters (without it every tool stops: "Could not find
#                             mandatory etc entry 'controlDict'"); its etc/bashrc is
#                             broken, do not source it. Pass both to MPI ranks
#                             (mpirun -x WM_PROJECT_DIR -x FOAM_ETC).
#   wetgranRoot               the checkout this file belongs to
# and defines
#   wetgranFoamLibrary        finds libwetgranViscosityModels.so (foam_solver/):
#                             $WETGRAN_FOAM_LIB (the file), else $WETGRAN_LIBDIR (its
#                             folder), else build/lib, build*/lib, build*/foam_solver,
#                             build* of the checkout; exports WETGRAN_FOAM_LIB (absolute),
#                             WETGRAN_LIBDIR and LD_LIBRARY_PATH (with WETGRAN_LIBDIR
#                             first). Returns 1 and prints how to build it if none is there.
#   foamOwnViscosityModel M   true if transportModel M is OpenFOAM's own (no library needed)

export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
export FOAM_ETC=${FOAM_ETC:-$WM_PROJECT_DIR/etc}
wetgranRoot=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

wetgranFoamLibrary()
{
    local name=libwetgranViscosityModels.so lib=${WETGRAN_FOAM_LIB:-} dir
    if [ -z "$lib" ] && [ -n "${WETGRAN_LIBDIR:-}" ]; then
        lib=$WETGRAN_LIBDIR/$name
    fi
    if [ -z "$lib" ]; then
        for dir in "$wetgranRoot"/build/lib "$wetgranRoot"/build*/lib \
                   "$wetgranRoot"/build*/foam_solver "$wetgranRoot"/build*; do
            if [ -f "$dir/$name" ]; then
                lib=$dir/$name
                break
            fi
        done
    fi
    if [ -z "$lib" ] || [ ! -f "$lib" ]; then
        echo "$name not found: build wetgran with -DWETGRAN_OPENFOAM=ON" \
             "(scripts/setup.sh --openfoam), or set WETGRAN_LIBDIR (its folder)" \
             "or WETGRAN_FOAM_LIB (the file)" >&2
        return 1
    fi
    WETGRAN_LIBDIR=$(cd "$(dirname "$lib")" && pwd)
    export WETGRAN_LIBDIR
    export WETGRAN_FOAM_LIB=$WETGRAN_LIBDIR/$(basename "$lib")
    export LD_LIBRARY_PATH=$WETGRAN_LIBDIR${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
}

foamOwnViscosityModel()
{
    case "$1" in
        Newtonian|powerLaw|CrossPowerLaw|BirdCarreau|HerschelBulkley|Casson|strainRateFunction) return 0 ;;
        *) return 1 ;;
    esac
}
