# Sourced by the tension and cyclic drivers after they set name, out, build, count and seed:
# the work directory and Open MPI settings of workdir.sh, then the specimen made in it, leaving
# gap = its installation gap [m].
source "$(dirname "${BASH_SOURCE[0]}")/workdir.sh"
read -r _ _ gap < <(bash "$(dirname "${BASH_SOURCE[0]}")/make_specimen.sh" "$build" "$count" "$seed" specimen.data)
