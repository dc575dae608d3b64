# Shared by scripts/*.sh: set-up and build helpers. Source it, don't run it.
# shellcheck shell=bash

EVERMAP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
EVERMAP_JOBS="${EVERMAP_JOBS:-2}"

log() { printf '[evermap] %s\n' "$*" >&2; }

# Installs what is missing (scripts/setup.sh is idempotent and quick when
# everything is there).
evermap_setup() {
  bash "$EVERMAP_ROOT/scripts/setup.sh" "$@"
}

# evermap_build <build-dir> [cmake args...]: configure (once) and build.
evermap_build() {
  local dir="$1"
  shift
  local generator=()
  command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    log "configuring $dir"
    cmake -S "$EVERMAP_ROOT" -B "$dir" "${generator[@]}" "$@" >/dev/null
  else
    cmake -S "$EVERMAP_ROOT" -B "$dir" "$@" >/dev/null
  fi
  log "building $dir (-j$EVERMAP_JOBS)"
  cmake --build "$dir" -j "$EVERMAP_JOBS"
}
