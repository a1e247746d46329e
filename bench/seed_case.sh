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
  old=${1:?usage: $usage}
  new=build/release/apps/ancat/ancat
  mode=${2:-}
  reps=${3:-2}
  scratch_folder
  line=$out/gardermoen-s25.toml
  seed_case_line "$line"
}
cpu_seconds() {
  python3 -c '
import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime)' "$@"
}
