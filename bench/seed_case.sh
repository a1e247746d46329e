# Sourced by the whole-run benchmarks of the seed case (bench/*.sh), not run on its own.
#   seed_case_line FILE   writes the example examples/gardermoen-s25.toml to FILE without run.band (so
#                         that an older ancat, from before the presets, reads it too) and with the damping
#                         measurements by absolute path (FILE may lie in another folder)
#   seed_case_200hz       the "200Hz" preset spelled out (contact wire 0.1 m, other wires 0.25 m,
#                         dt 1e-4 s; docs/validation.md section 3), linearised formulation
#   scratch_folder        sets out to a new temporary folder, removed when the script exits
#   seed_case_setup USAGE OLD [quick] [REPS]
#                         the old-against-new scripts' arguments: sets old, new (this build), mode,
#                         reps (default 2), out (scratch_folder) and line (seed_case_line there)
#   cpu_seconds CMD...    runs CMD (its output discarded) and prints its user + system CPU seconds
#                         and its wall seconds
#   ancat_of OLD          the ancat binary OLD names: OLD itself when it is an executable, else a
#                         git revision (HEAD~1, a tag, a hash) built Release, target ancat, in a
#                         worktree build/ref-<hash> (kept: a second call reuses it; minutes the first time)
#   bench_provenance OLD_BINARY [OLD_GIVEN]
#                         prints what is compared and where: this build's commit (and whether the
#                         tree has changes), its build type, OLD's path, revision or SHA-256, the
#                         CPUs the benchmark may use and the load average (a busy machine slows both)
seed_case_line() {
  sed -e '/^band = /d' -e "s|^measurements = \"|measurements = \"$PWD/examples/|" examples/gardermoen-s25.toml >"$1"
}
seed_case_200hz=(--set run.time_step_s=1e-4 --set mesh.contact_element_length_m=0.1 --set mesh.element_length_m=0.25
                 --set run.formulation=linearised)
scratch_folder() {
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
}
seed_case_setup() {
  local usage=$1
  shift
  old=$(ancat_of "${1:?usage: $usage}")
  new=build/release/apps/ancat/ancat
  bench_provenance "$old" "$1"
  mode=${2:-}
  reps=${3:-2}
  scratch_folder
  line=$out/gardermoen-s25.toml
  seed_case_line "$line"
}
cpu_seconds() {
  python3 -c '
import resource, subprocess, sys, time
start = time.monotonic()
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
wall = time.monotonic() - start
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime, wall)' "$@"
}
ancat_of() {
  local given=$1
  if [ -x "$given" ] && [ -f "$given" ]; then
    echo "$given"
    return
  fi
  local rev
  rev=$(git rev-parse --short "$given^{commit}" 2>/dev/null) ||
    { echo "bench: '$given' is neither an ancat binary nor a git revision" >&2; return 2; }
  local tree=build/ref-$rev
  if [ ! -x "$tree/build/release/apps/ancat/ancat" ]; then
    echo "bench: building $given ($rev) in $tree (target ancat, Release)..." >&2
    git worktree remove --force "$tree" >/dev/null 2>&1 || true
    rm -rf "$tree"
    git worktree prune
    git worktree add --detach "$tree" "$rev" >/dev/null
    (cd "$tree" && cmake --preset release >/dev/null && cmake --build --preset release --target ancat -j "$(nproc)" >/dev/null)
  fi
  echo "$tree/build/release/apps/ancat/ancat"
}
bench_provenance() {
  local old_binary=$1 old_given=${2:-$1}
  local commit dirty="" type
  commit=$(git rev-parse --short HEAD)
  git diff --quiet HEAD -- src apps CMakeLists.txt 2>/dev/null || dirty=" + uncommitted changes in src/apps"
  type=$(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' build/release/CMakeCache.txt 2>/dev/null)
  echo "# new: build/release/apps/ancat/ancat, commit $commit$dirty, ${type:-unknown} build"
  if [ -n "$old_binary" ]; then
    local what
    if [ "$old_binary" = "$old_given" ]; then
      what="SHA-256 $(sha256sum "$old_binary" | cut -c1-16)…"
    else
      what="revision $old_given = $(git rev-parse --short "$old_given^{commit}")"
    fi
    echo "# old: $old_binary ($what)"
  fi
  echo "# CPUs allowed: $(taskset -pc $$ 2>/dev/null | sed 's/.*: //') of $(nproc --all);" \
       "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
}
