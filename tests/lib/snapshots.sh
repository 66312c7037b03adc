# Sourced by the bit-for-bit tests (reproduce.sh, migration.sh), after lib/columns.sh: MPI for
# root in a container, and the rows of one snapshot of a LIGGGHTS dump.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export OMPI_MCA_hwloc_base_binding_policy=none
fj_at_step() {  # fj_at_step DUMP STEP: the rows of the snapshot at STEP
  awk -v want="$2" '/^ITEM: TIMESTEP/ { getline; s = $1; rows = 0; next } /^ITEM: (ATOMS|ENTRIES)/ { rows = 1; next }
       /^ITEM:/ { rows = 0; next } rows && s == want' "$1"
}
fj_bonds_at_step() {  # fj_bonds_at_step DUMP STEP: a flatjoint/local snapshot sorted by its two atom IDs
  local t; t=$(fj_cols "$1" "c_fjl[1]" "c_fjl[2]") || return 1
  fj_at_step "$1" "$2" | sort -n -k${t% *},${t% *} -k${t#* },${t#* }
}
