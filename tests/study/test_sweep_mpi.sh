#!/usr/bin/env bash
# acs-sweep under a real mpirun (OpenMPI), oversubscribed on this small machine:
#   same  — sweep.csv byte-identical for --jobs 1 and 2 and for mpirun -np 1, 2 and 3 (also
#           with threads in each rank, and with more ranks than chunks); one summary, by rank 0;
#   kill  — a rank killed mid-run ends the job non-zero, with no sweep.csv and no partial file left (at the latest after the next run into the folder);
#           mpirun names the rank, rank 0 the samples it was waiting for;
#   differ — ranks given other flags, or a --dispersions file of the same name with other
#           contents, end the job with exit 2 and no sweep.csv; rank 0 names the rank.
#   test_sweep_mpi.sh same|kill|differ ACS_SWEEP
set -euo pipefail
mode=$1
bin=$2
out=$(mktemp -d)
source "$(dirname "$0")/../cli/bad_input.sh"
command -v mpirun >/dev/null || acs_require_or_skip mpirun
job=
cleanup() {
  # mpirun ends its ranks when it is ended.
  [ -z "$job" ] || kill -TERM "$job" 2>/dev/null || true
  [ -z "$job" ] || wait "$job" 2>/dev/null || true
  rm -rf "$out"
}
trap cleanup EXIT
# OpenMPI refuses root unless told twice; --oversubscribe allows more ranks than cores.
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
# Under the asan preset: OpenMPI never frees its own start-up allocations (none of them ours),
# so leak checking is off in the ranks; every other ASan check stays on.
mpi=(env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
  mpirun --oversubscribe --mca btl self,vader)

case $mode in
  same)
    flags=(--samples 90 --seed 13 --duration 2 --inertia-moment-scatter 0.1 --initial-rate-deg-s 1)
    "$bin" "${flags[@]}" --jobs 1 --out "$out/j1" >/dev/null
    "$bin" "${flags[@]}" --jobs 2 --out "$out/j2" >/dev/null
    cmp "$out/j1/sweep.csv" "$out/j2/sweep.csv" || fail "--jobs 1 and 2 differ"
    for np in 1 2 3; do
      "${mpi[@]}" -np "$np" "$bin" "${flags[@]}" --jobs 1 --out "$out/np$np" >"$out/np$np.txt"
      cmp "$out/j1/sweep.csv" "$out/np$np/sweep.csv" || fail "mpirun -np $np differs from --jobs 1"
      [ "$(grep -c '^convergence fraction' "$out/np$np.txt")" -eq 1 ] ||
        fail "-np $np printed the summary $(grep -c '^convergence fraction' "$out/np$np.txt") times"
      grep -q "with $np ranks x 1 jobs: " "$out/np$np.txt" || fail "-np $np: no rank count in the summary"
    done
    "${mpi[@]}" -np 2 "$bin" "${flags[@]}" --jobs 2 --out "$out/np2j2" >/dev/null
    cmp "$out/j1/sweep.csv" "$out/np2j2/sweep.csv" || fail "mpirun -np 2 --jobs 2 differs"
    # Two samples over three ranks: one rank owns no chunk at all.
    "$bin" --samples 2 --duration 1 --out "$out/small1" >/dev/null
    "${mpi[@]}" -np 3 "$bin" --samples 2 --duration 1 --out "$out/small3" >/dev/null
    cmp "$out/small1/sweep.csv" "$out/small3/sweep.csv" || fail "an idle rank changed the sweep"
    # A bad flag: exit 2 from every rank, and one line from rank 0 only.
    set +e
    "${mpi[@]}" -np 2 "$bin" --samples 0 >/dev/null 2>"$out/err"
    rc=$?
    set -e
    [ "$rc" -eq 2 ] || fail "a bad flag under mpirun exited $rc"
    [ "$(grep -c '^acs-sweep: ' "$out/err")" -eq 1 ] || fail "not one message: $(cat "$out/err")"
    # A file only rank 1 cannot read (as on a node without it): exit 2, and rank 0 says so.
    set +e
    "${mpi[@]}" -np 2 sh -c 'if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then set -- --dispersions /nonexistent.toml; fi
                             exec "$0" --samples 2 --duration 1 "$@"' "$bin" >/dev/null 2>"$out/err"
    rc=$?
    set -e
    [ "$rc" -eq 2 ] || fail "a rank's bad input exited $rc"
    [ "$(grep -c '^acs-sweep: another rank rejected the input' "$out/err")" -eq 1 ] ||
      fail "rank 0 did not say another rank rejected the input: $(cat "$out/err")"
    ;;
  kill)
    # Long enough (about 20 s on one core per rank) that the kill lands mid-run.
    "${mpi[@]}" -np 2 "$bin" --samples 40000 --duration 20 --jobs 1 --out "$out/run" \
      >"$out/stdout" 2>"$out/stderr" &
    job=$!
    # Rank 0 opens the partial file when the ranks have agreed on the flags and the run begins
    # (within seconds; the bound is generous for the slow sanitizer build).
    rank1=
    for _ in $(seq 300); do
      for p in $(pgrep -P "$job" || true); do
        tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && rank1=$p
      done
      partial=$(find "$out/run" -name '.sweep.csv.partial-*' 2>/dev/null | head -1 || true)
      [ -n "$rank1" ] && [ -n "$partial" ] && break
      sleep 0.1
    done
    [ -n "$rank1" ] && [ -n "$partial" ] || fail "the run did not get going: $(cat "$out/stderr")"
    sleep 1
    kill -KILL "$rank1"
    for _ in $(seq 300); do
      kill -0 "$job" 2>/dev/null || break
      sleep 0.1
    done
    ! kill -0 "$job" 2>/dev/null || fail "mpirun still running 30 s after a rank was killed"
    set +e
    wait "$job"
    rc=$?
    set -e
    job=
    [ "$rc" -ne 0 ] || fail "mpirun exited 0 after a rank was killed"
    [ ! -e "$out/run/sweep.csv" ] || fail "a sweep.csv after a rank was killed"
    # Rank 0 removes its partial file when mpirun ends it with SIGTERM; when mpirun's SIGKILL
    # comes first, the next run into the folder removes it (its writer is gone). mpirun may
    # end before rank 0 has (a sanitizer build's exit takes a while): wait for rank 0 first.
    left=$(find "$out/run" -name '.sweep.csv.partial-*' | head -1)
    if [ -n "$left" ]; then
      writer=${left##*.partial-}
      for _ in $(seq 100); do
        kill -0 "$writer" 2>/dev/null || break
        sleep 0.1
      done
      ! kill -0 "$writer" 2>/dev/null || fail "rank 0 (pid $writer) still running 10 s after mpirun"
    fi
    if [ -n "$(find "$out/run" -name '.sweep.csv.partial-*')" ]; then
      "$bin" --samples 2 --duration 1 --jobs 1 --out "$out/run" >/dev/null 2>"$out/next.err" ||
        fail "the next run into the folder failed: $(cat "$out/next.err")"
      [ -z "$(find "$out/run" -name '.sweep.csv.partial-*')" ] ||
        fail "the partial file of the killed run was left, also after the next run"
    fi
    grep -q 'process rank 1 .*exited on signal 9' "$out/stderr" ||
      fail "mpirun did not name rank 1: $(cat "$out/stderr")"
    # Rank 0, ended by mpirun, says which samples it was waiting for and from which rank; mpirun
    # may already have stopped forwarding output by then (about 1 run in 10 under ASan), so the
    # line is checked when it is there.
    if grep -q '^acs-sweep: stopped' "$out/stderr"; then
      grep -q '^acs-sweep: stopped by signal 15 at samples [0-9]*-[0-9]* of rank [01]; no sweep.csv written$' \
        "$out/stderr" || fail "rank 0's stop message is malformed: $(grep '^acs-sweep: stopped' "$out/stderr")"
    fi
    ;;
  differ)
    flags=(--samples 20 --duration 1 --jobs 1)
    # differ_by WHAT ARGS...: the job of ARGS (an mpirun command line) exits 2 with no sweep.csv,
    # and rank 0 names rank 1 in one line.
    differ_by() {
      local what=$1
      shift
      set +e
      "$@" >/dev/null 2>"$out/err"
      rc=$?
      set -e
      [ "$rc" -eq 2 ] || fail "ranks with $what exited $rc: $(cat "$out/err")"
      [ ! -e "$out/a/sweep.csv" ] || fail "ranks with $what wrote a sweep.csv"
      [ "$(grep -c '^acs-sweep: rank 1 was given other arguments' "$out/err")" -eq 1 ] ||
        fail "rank 0 did not name rank 1 for $what: $(cat "$out/err")"
    }
    differ_by "another --seed" "${mpi[@]}" -np 1 "$bin" "${flags[@]}" --out "$out/a" \
      : -np 1 "$bin" "${flags[@]}" --out "$out/a" --seed 2
    differ_by "a flag more" "${mpi[@]}" -np 2 sh -c \
      'if [ "$OMPI_COMM_WORLD_RANK" = 1 ]; then set -- "$@" --initial-rate-deg-s 1; fi; exec "$@"' \
      "$bin" "$bin" "${flags[@]}" --out "$out/a"
    # The same file name beside each rank, with other contents (as on two nodes).
    mkdir -p "$out/n0" "$out/n1"
    echo "inertia-moment-scatter = 0.1" >"$out/n0/set.toml"
    echo "inertia-moment-scatter = 0.2" >"$out/n1/set.toml"
    differ_by "other dispersion files" "${mpi[@]}" -np 1 -wdir "$out/n0" "$bin" "${flags[@]}" \
      --dispersions set.toml --out "$out/a" : -np 1 -wdir "$out/n1" "$bin" "${flags[@]}" \
      --dispersions set.toml --out "$out/a"
    # The same contents beside each rank: the job runs, as one process would.
    cp "$out/n0/set.toml" "$out/n1/set.toml"
    "${mpi[@]}" -np 1 -wdir "$out/n0" "$bin" "${flags[@]}" --dispersions set.toml --out "$out/b" \
      : -np 1 -wdir "$out/n1" "$bin" "${flags[@]}" --dispersions set.toml --out "$out/b" >/dev/null
    (cd "$out/n0" && "$bin" "${flags[@]}" --dispersions set.toml --out "$out/one") >/dev/null
    cmp "$out/one/sweep.csv" "$out/b/sweep.csv" || fail "equal files beside the ranks changed the sweep"
    ;;
  *)
    fail "unknown mode $mode"
    ;;
esac
echo "acs-sweep under mpirun ($mode): all checks passed"
