# Sourced by expect_error.sh and expect_warning.sh with their arguments
# [--np N --mpiexec M] EXE SCRIPT MESSAGE [bplbm args...]: runs EXE -in SCRIPT (on N MPI ranks,
# killed after 120 s) and leaves its output in $out, its exit status in $status, and $np,
# $message.
np=1 mpiexec=mpirun
while [ $# -gt 0 ]; do
  case "$1" in
    --np) np=$2; shift 2 ;;
    --mpiexec) mpiexec=$2; shift 2 ;;
    *) break ;;
  esac
done
exe=$1 script=$2 message=$3
shift 3
launch=()
[ "$np" -gt 1 ] && launch=("$mpiexec" --allow-run-as-root --oversubscribe -np "$np")
out=$(timeout 120 "${launch[@]}" "$exe" -in "$script" -log none "$@" 2>&1)
status=$?
