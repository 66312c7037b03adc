# Sourced by the example drivers after they set name and out (and jobs for run_cases; resume_work for a
# resumable run): makes a fresh work directory next to
# $out (the results replace $out only when a run finishes: `finish_run`), reports where partial
# results stay if the run stops, and sets Open MPI up for root and for side-by-side runs.
out=$(realpath -m "$out")   # absolute: the drivers change directory before the final move
mkdir -p "$(dirname "$out")"
if [ -n "${resume_work:-}" ]; then   # a resumable run (examples/wst/run.sh FJ_CHECKPOINT): its fixed work directory
  work=$resume_work && mkdir -p "$work"
  trap 'echo "$name: stopped; partial results kept in $work: the same command continues them" >&2' ERR
else
  work=$(mktemp -d "${out%/}.run.XXXXXX")
  trap 'echo "$name: stopped; partial results kept in $work" >&2' ERR
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# separate mpirun calls side by side: without this each would pin its rank 0 to the same core
export OMPI_MCA_hwloc_base_binding_policy=none
cd "$work"

finish_run() {  # replaces $out with the finished work directory
  trap - ERR
  rm -rf "$out" && mv "$work" "$out"
}

run_cases() {  # FUNCTION CASE...: runs FUNCTION CASE for each case, $jobs at a time; a failed or
  # interrupted case stops the others, and the driver then ends with the work directory kept
  local fn=$1 c p failed=0
  shift
  case_pids=()
  trap 'kill "${case_pids[@]}" 2> /dev/null || true' EXIT
  for c in "$@"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.2; done
    "$fn" "$c" & case_pids+=($!)
  done
  for p in "${case_pids[@]}"; do wait "$p" || failed=1; done
  trap - EXIT
  [ "$failed" -eq 0 ] || { echo "$name: a case failed; partial results kept in $work" >&2; exit 1; }
}
