# Shared by scripts/run-paper and scripts/test: install what is missing, configure, build.
# Sourced, not run. Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

HANDEXO_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD_DIR=${HANDEXO_BUILD_DIR:-$HANDEXO_ROOT/build}
JOBS=${HANDEXO_JOBS:-$(nproc)}

# Debian 12 packages handexo builds and runs with (xz-utils and patch unpack and patch the
# Release Simbody's source, below; a minimal Debian 12 has neither for sure)
HANDEXO_PACKAGES=(
    build-essential cmake pkg-config
    libsimbody-dev coinor-libipopt-dev libeigen3-dev libtinyxml2-dev
    libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
    gnuplot-nox libmatio-dev libnlopt-cxx-dev
    xz-utils patch
)
# and what scripts/test needs beyond them: Open MPI for the MPI build of handexo sweep, Python
# for scripts/check-layers
HANDEXO_TEST_PACKAGES=(libopenmpi-dev openmpi-bin python3)
# the viewer: Node.js and npm build its page (three.js and esbuild by `npm ci` from
# viewer/package-lock.json), headless Chromium draws the pictures (handexo snapshot, the paper's
# Figs. 2b and 12) and runs the browser tests
HANDEXO_VIEWER_PACKAGES=(nodejs npm chromium)

# a package counts as present when its program is, whoever installed it (a nodejs from another
# source brings its own npm and conflicts with Debian's)
declare -A HANDEXO_PACKAGE_PROGRAM=([nodejs]=node [npm]=npm [chromium]=chromium)

say() { printf '\033[1m==> %s\033[0m\n' "$*" >&2; }

install_packages() {
    local missing=()
    for p in "${HANDEXO_PACKAGES[@]}"; do
        local program=${HANDEXO_PACKAGE_PROGRAM[$p]:-}
        [ -n "$program" ] && command -v "$program" >/dev/null && continue
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    if [ ${#missing[@]} -eq 0 ]; then
        say "all ${#HANDEXO_PACKAGES[@]} Debian packages are installed"
        return
    fi
    say "installing missing Debian packages: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Simbody in Release. Debian's libsimbody3.7 is built without NDEBUG (its checked casts and element
# accessors run in every realization, about half of a run's instructions); the same version built
# from Debian's own source package in Release runs handexo about 1.8x faster. It is built once
# (about 9 minutes on 2 cores) into a cache shared by every build folder; where it cannot be
# fetched or built, handexo builds on Debian's package as before. HANDEXO_SIMBODY=debian skips it.
# The build applies scripts/simbody-patches/*.patch (CPodes' vector arithmetic without temporary
# Vectors: a fifth of a run's instructions; the results are bit-identical); the cache's name says
# which patches it holds, so a new patch builds a new cache beside the old one.
SIMBODY_PATCHES=$(cd "$(dirname "${BASH_SOURCE[0]}")/simbody-patches" && pwd)
SIMBODY_PREFIX=${HANDEXO_SIMBODY_PREFIX:-${XDG_CACHE_HOME:-$HOME/.cache}/handexo/simbody-3.7-release-p1}
SIMBODY_ARGS=()

# Debian's apt sources as deb-src, in a private folder: the system's configuration is not touched
simbody_source_lists() {
    local dir=$1
    mkdir -p "$dir/sources.d" "$dir/lists/partial"
    for f in /etc/apt/sources.list.d/*.sources; do
        [ -e "$f" ] && sed 's/^Types:.*/Types: deb-src/' "$f" >"$dir/sources.d/$(basename "$f")"
    done
    if [ -e /etc/apt/sources.list ]; then
        sed -n 's/^deb \(.*\)/deb-src \1/p' /etc/apt/sources.list >"$dir/sources.d/system.list"
    fi
}

build_release_simbody() {
    local work
    work=$(mktemp -d /tmp/handexo-simbody.XXXXXX)
    chmod 755 "$work"  # apt fetches as its own user, _apt
    simbody_source_lists "$work"
    local apt=(apt-get -qq -o Dir::Etc::sourcelist=/dev/null -o "Dir::Etc::sourceparts=$work/sources.d"
               -o "Dir::State::Lists=$work/lists")
    say "fetching Debian's Simbody source package (simbody 3.7+dfsg, 36 MB)"
    # downloaded only, and unpacked with tar: dpkg-source (dpkg-dev) need not be installed, and
    # Debian's three patches concern the visualizer's path, BSD and its tests, none of which is built
    "${apt[@]}" update &&
        (cd "$work" && "${apt[@]}" source --download-only simbody=3.7+dfsg-3 >"$work/source.log" 2>&1) &&
        tar -xJf "$work"/simbody_3.7+dfsg.orig.tar.xz -C "$work" || {
        say "could not fetch Simbody's source package"; rm -rf "$work"; return 1; }
    local src
    src=$(find "$work" -maxdepth 1 -type d -name 'simbody-*' | head -1)
    [ -n "$src" ] || { rm -rf "$work"; return 1; }
    local patch
    for patch in "$SIMBODY_PATCHES"/*.patch; do
        patch -d "$src" -p1 -s <"$patch" || { say "could not apply $patch"; rm -rf "$work"; return 1; }
    done
    say "building Simbody 3.7 in Release into $SIMBODY_PREFIX (once; about 9 minutes on 2 cores)"
    cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$SIMBODY_PREFIX" \
        -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DBUILD_VISUALIZER=OFF \
        -DBUILD_STATIC_LIBRARIES=OFF -DINSTALL_DOCS=OFF \
        -DSIMBODY_VISUALIZER_INSTALL_DIR="$SIMBODY_PREFIX/libexec/simbody" >"$work/configure.log" 2>&1 &&
        cmake --build "$work/build" -j "$JOBS" >"$work/build.log" 2>&1 &&
        cmake --install "$work/build" >"$work/install.log" 2>&1 || {
        tail -20 "$work"/*.log >&2; rm -rf "$work" "$SIMBODY_PREFIX"; return 1; }
    touch "$SIMBODY_PREFIX/.handexo-complete"
    rm -rf "$work"
}

# SIMBODY_ARGS: the CMake arguments that make a handexo build use the Release Simbody, or none
use_release_simbody() {
    SIMBODY_ARGS=()
    [ "${HANDEXO_SIMBODY:-release}" = debian ] && { say "Simbody: Debian's package (HANDEXO_SIMBODY=debian)"; return; }
    if [ ! -e "$SIMBODY_PREFIX/.handexo-complete" ] && ! build_release_simbody; then
        say "Simbody: could not fetch or build the Release Simbody; using Debian's package"
        return
    fi
    local config
    config=$(find "$SIMBODY_PREFIX" -name SimbodyConfig.cmake | head -1)
    [ -n "$config" ] || { say "Simbody: no SimbodyConfig.cmake in $SIMBODY_PREFIX; using Debian's package"; return; }
    SIMBODY_ARGS=(-DSimbody_DIR="$(dirname "$config")")
    say "Simbody: Release build in $SIMBODY_PREFIX"
}

configure_and_build() {
    use_release_simbody
    say "configuring a Release build in $BUILD_DIR"
    cmake -S "$HANDEXO_ROOT" -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "${SIMBODY_ARGS[@]}" "$@" >/dev/null
    say "building with $JOBS jobs"
    cmake --build "$BUILD_DIR" -j "$JOBS"
}

# A sweep's summary.csv without the columns of run times (timing.*, wall_time_s), for comparing
# two runs of one sweep; fields are split as CSV (a case id or a vector parameter,
# "[80.0,200.0,200.0]", holds commas inside its quotes). mawk has no FPAT.
strip_run_times() {
    awk 'function split_csv(line, f,    n, i, c, q, field) {
             n = 0; q = 0; field = ""
             for (i = 1; i <= length(line); i++) {
                 c = substr(line, i, 1)
                 if (c == "\"") q = !q
                 if (c == "," && !q) { f[++n] = field; field = "" } else field = field c
             }
             f[++n] = field
             return n
         }
         { n = split_csv($0, f) }
         NR == 1 { for (i = 1; i <= n; i++) keep[i] = (f[i] !~ /^timing\./ && f[i] != "wall_time_s") }
         { line = ""; for (i = 1; i <= n; i++) if (keep[i]) line = line f[i] ","; print line }' "$1"
}
