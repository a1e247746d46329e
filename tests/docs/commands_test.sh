#!/usr/bin/env bash
# Every command block of README.md and docs/use/*.md, run as written from a copy of the repository
# root (issue #17 item 3): the ```sh blocks line by line in one shell per page (so a page's later
# commands see its earlier results), then its ```python blocks with Debian's python3. Short
# settings come from this script, not from the commands: `ancat` here is a wrapper that adds
# run.distance_m (run, mc, validate), cuts --samples to 2 and --speeds to two, and coarsens
# `elasticity --step`; `mpirun -n K` runs 2 ranks; Python gets the same through ancat.load_config
# and ancat.campaign. `make ...` lines are skipped (make test runs this). Fails on any command
# that exits other than 0 (validate: 0 or 1, its documented known deviations), and on any
# reference to ../shared/ in what a user reads (README, docs, examples).
# Usage: ANCAT=path/to/ancat BUILD=path/to/build commands_test.sh SOURCE_DIR
set -uo pipefail
source_dir=$(cd "${1:?usage: commands_test.sh SOURCE_DIR}" && pwd)
ancat=$(cd "$(dirname "$ANCAT")" && pwd)/$(basename "$ANCAT")
build=${BUILD:-$source_dir/build/release}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0

# No user-facing text points into the developers' ../shared/ folder.
if hits=$(grep -rn '\.\./shared' "$source_dir/README.md" "$source_dir/docs" "$source_dir/examples" \
            "$source_dir/python/ancat" 2>/dev/null); then
  echo "FAIL references to ../shared/ in user-facing files:"
  echo "$hits"
  failed=1
fi

# The wrapper: the documented command at short settings.
mkdir -p "$work/bin"
cat >"$work/bin/ancat" <<EOF
#!/usr/bin/env bash
sub=\${1:-}; [ \$# -gt 0 ] && shift
args=()
while [ \$# -gt 0 ]; do
  case "\$1" in
    --samples) args+=(--samples 2); shift 2 ;;
    --speeds) args+=(--speeds "\$(echo "\$2" | cut -d, -f1-2)"); shift 2 ;;
    --step) args+=(--step 5); shift 2 ;;
    *) args+=("\$1"); shift ;;
  esac
done
case "\$sub" in
  run|mc|validate) args+=(--set run.distance_m=3) ;;
  elasticity) [[ " \${args[*]} " == *" --step "* ]] || args+=(--step 5) ;;
esac
exec "$ancat" "\$sub" "\${args[@]}"
EOF
cat >"$work/bin/mpirun" <<'EOF'
#!/usr/bin/env bash
# Two ranks here (as root in CI: Open MPI must be told); one process where there is no Open MPI.
[ "$1" = -n ] && shift 2
[ -x /usr/bin/mpirun ] || exec "$@"
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 exec /usr/bin/mpirun --oversubscribe -n 2 "$@"
EOF
chmod +x "$work/bin/ancat" "$work/bin/mpirun"

# fresh_root DIR: a copy of what a checkout has at its root (build/release: the tested build).
fresh_root() {
  mkdir -p "$1/build"
  cp -r "$source_dir/examples" "$1/"
  ln -s "$build" "$1/build/release"
}

# Python: short settings through the API itself.
cat >"$work/short_prelude.py" <<'EOF'
import ancat
_load, _campaign = ancat.load_config, ancat.campaign
def _short_load(path, overrides=None, *a, **k):
    overrides = dict(overrides or {})
    overrides["run.distance_m"] = 3
    return _load(path, overrides, *a, **k)
def _short_campaign(config, samples, seed=1, speeds=None, **k):
    return _campaign(config, min(int(samples), 2), seed, (speeds or [])[:2] or None, **k)
_copy = ancat.Config.copy
def _short_copy(self, overrides=None):
    copied = _copy(self, overrides)
    copied.overrides["run.distance_m"] = 3
    return copied
ancat.load_config, ancat.campaign, ancat.Config.copy = _short_load, _short_campaign, _short_copy
EOF

# blocks FILE LANG: the fenced blocks of language LANG, continuation lines joined, one command a line.
blocks() {
  awk -v lang="$2" '
    /^[ \t]*```/ {
      fence = $0; sub(/^[ \t]+/, "", fence)
      if (inside) { inside = 0; next }
      if (fence == "```" lang) { inside = 1; indent = match($0, /[^ \t]/) - 1 }
      next
    }
    inside {
      line = substr($0, indent + 1)
      if (pending != "") { line = pending " " line; pending = "" }
      if (line ~ /\\$/) { sub(/\\$/, "", line); pending = line; next }
      print line
    }' "$1"
}

for page in "$source_dir/README.md" "$source_dir"/docs/use/*.md; do
  name=${page#"$source_dir"/}
  commands=$(blocks "$page" sh)
  python=$(blocks "$page" python)
  [ -z "$commands$python" ] && continue
  root=$work/$(echo "$name" | tr '/.' '__')  # each page from a fresh checkout
  fresh_root "$root"
  count=0
  while IFS= read -r command; do
    case "$command" in ''|'#'*|make\ *|'$ '*) continue ;; esac
    count=$((count + 1))
    (cd "$root" && PATH="$work/bin:$PATH" timeout 300 bash -e -c "$command" </dev/null \
      >"$work/last.log" 2>&1)
    rc=$?
    if [ $rc -ne 0 ] && ! { [ $rc -eq 1 ] && [[ "$command" == *"ancat validate"* ]]; }; then
      echo "FAIL $name: \`$command\` exited $rc:"
      tail -5 "$work/last.log"
      failed=1
    fi
  done <<<"$commands"
  if [ -n "$python" ]; then
    count=$((count + 1))
    { cat "$work/short_prelude.py"; echo "$python"; } >"$work/page.py"
    if ! (cd "$root" && PATH="$work/bin:$PATH" PYTHONPATH="$build/python" timeout 300 /usr/bin/python3 \
          "$work/page.py" </dev/null >"$work/last.log" 2>&1); then
      echo "FAIL $name: its Python block:"
      tail -5 "$work/last.log"
      failed=1
    fi
  fi
  echo "$name: $count command(s) run"
done
[ $failed -eq 0 ] && echo "every documented command runs"
exit $failed
