#!/usr/bin/env bash
# Bad invocations of a solver binary: each must exit with the expected code and a message
# containing the expected text. First the configuration corpus of data/cases/bad (the files of
# this solver, by their '# solver:' header; config_test.cpp checks the full located message),
# then command lines, output directories and checkpoints.
#   bad_invocations_test.sh BINARY CASE_FILE -- --set OVERRIDES...   (overrides: a tiny, fast case)
set -u
bin="$1" case_file="$2"
shift 2
[ "${1:-}" = "--" ] && shift
tiny=("$@")
work="$(mktemp -d)"
trap 'chmod -R u+rwx "$work" 2> /dev/null; rm -rf "$work"' EXIT
passed=0 failed=0
# expect CODE TEXT ARGS...: runs the binary with ARGS; checks the exit code and stderr.
expect() {
  local code="$1" text="$2"
  shift 2
  "$bin" "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  if [ $rc -eq "$code" ] && grep -qF -- "$text" "$work/err"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAIL: $bin $* -> exit $rc (expected $code), stderr: $(head -3 "$work/err") (expected text: $text)"
  fi
}

# The configuration corpus: exit 2 and the '# expect:' text, before any computation.
case "$(basename "$bin")" in
  bendcap-axisym) solver=axisym ;;
  *) solver=threed ;;
esac
corpus=0
for bad in "$(dirname "$case_file")/../bad"/*.toml; do
  grep -q "^# solver: $solver\$" "$bad" || continue
  corpus=$((corpus + 1))
  expect 2 "$(sed -n 's/^# expect: //p' "$bad")" "$bad" --out "$work/corpus_$corpus"
done
[ $corpus -gt 0 ] || { echo "FAIL: no corpus files for $solver"; exit 1; }

# The configuration file.
expect 2 "no_such.toml: no such file" "$work/no_such.toml" --out "$work/o1"
mkdir "$work/a_directory.toml"
expect 2 "is a directory, expected a TOML file" "$work/a_directory.toml" --out "$work/o2"
printf '\x00\x01\x02binary\xff\xfe' > "$work/binary.toml"
expect 2 "binary.toml" "$work/binary.toml" --out "$work/o3"
if [ "$(id -u)" -ne 0 ]; then  # root reads any file
  cp "$case_file" "$work/unreadable.toml" && chmod 000 "$work/unreadable.toml"
  expect 2 "unreadable.toml: cannot be read" "$work/unreadable.toml" --out "$work/o4"
fi
expect 2 "CONFIG is required (unless --restart)" --out "$work/o5"
# Not regular files: refused unopened (/dev/zero grew memory without end, a FIFO blocked).
expect 2 "/dev/zero: not a regular file" /dev/zero --out "$work/o5a"
mkfifo "$work/fifo.toml"
expect 2 "fifo.toml: not a regular file" "$work/fifo.toml" --out "$work/o5b"
head -c 1048577 /dev/zero | tr '\0' '#' > "$work/huge.toml"
expect 2 "huge.toml: larger than 1 MiB" "$work/huge.toml" --out "$work/o5c"

# --set with bad values.
expect 2 "--set: time.dt: wrong type (got \"abc\"" "$case_file" --set time.dt='"abc"' --out "$work/o6"
expect 2 "--set: time.dt: out of range (got -1" "$case_file" --set time.dt=-1 --out "$work/o7"
expect 2 "is not of the form section.key=value" "$case_file" --set dt=1 --out "$work/o8"
expect 2 "--set: time.volume_change_limit: out of range (got 0" "$case_file" --set time.volume_change_limit=0 --out "$work/o9"
expect 2 "--set: output.checkpoint_every: out of range (got nan" "$case_file" --set output.checkpoint_every=nan --out "$work/o10"
expect 2 "did you mean 'time.t_end'" "$case_file" --set time.tend=1 --out "$work/o11"

# The output directory.
touch "$work/a_file"
expect 2 "output path $work/a_file exists and is not a directory" "$case_file" --out "$work/a_file"
expect 2 "cannot create output directory $work/a_file/sub" "$case_file" --out "$work/a_file/sub"
expect 2 "cannot create output directory /proc/bendcap-test" "$case_file" --out /proc/bendcap-test
mkdir -p "$work/full" && touch "$work/full/x"
expect 2 "is not empty (use --overwrite)" "$case_file" --out "$work/full"

# --restart: missing, not a checkpoint, damaged, truncated, incompatible.
"$bin" "$case_file" "${tiny[@]}" --set time.dt=0.0009765625 --set time.t_end=0.001953125 --out "$work/good" --quiet ||
  { echo "FAIL: the run that makes a checkpoint exited $?"; exit 1; }
cp=("$work/good/checkpoint.bin")
expect 2 "no_such.bin: no such checkpoint file" --restart "$work/no_such.bin" --out "$work/r1"
expect 2 "not a bendcap checkpoint" --restart "$case_file" --out "$work/r2"
head -c -10 "${cp[0]}" > "$work/truncated.bin"
expect 2 "truncated.bin: truncated or damaged checkpoint" --restart "$work/truncated.bin" --out "$work/r3"
cp "${cp[0]}" "$work/flipped.bin"
size=$(stat -c %s "$work/flipped.bin")
printf '\x55' | dd of="$work/flipped.bin" bs=1 seek=$((size - 20)) conv=notrunc status=none
expect 2 "flipped.bin: damaged checkpoint (checksum mismatch)" --restart "$work/flipped.bin" --out "$work/r4"
expect 2 "differs from the checkpoint's in" --restart "${cp[0]}" --set fluid.viscosity_ratio=3 --out "$work/r5"
expect 2 "fluid.viscosity_ratio (checkpoint" --restart "${cp[0]}" --set fluid.viscosity_ratio=3 --out "$work/r6"
expect 2 "time.integrator (checkpoint" --restart "${cp[0]}" --set time.integrator=rk4 --out "$work/r7"
expect 2 "time.dt (checkpoint 0.0009765625, now 5e-04)" --restart "${cp[0]}" --set time.dt=5e-4 --out "$work/r8"
expect 2 "would make the step" --restart "${cp[0]}" --set time.t_end=0.003 --out "$work/r9"
expect 2 "beyond time.t_end" --restart "${cp[0]}" --set time.t_end=0.0009765625 --out "$work/r10"
expect 2 "is not empty (use --overwrite)" --restart "${cp[0]}" --out "$work/full"
expect 2 "/dev/zero: not a regular file" --restart /dev/zero --out "$work/r11"
mkfifo "$work/fifo.bin"
expect 2 "fifo.bin: not a regular file" --restart "$work/fifo.bin" --out "$work/r12"
# A header edited by hand (outside the payload checksum) that no longer says what the payload holds.
sed '0,/^step: /s/^step: .*/step: 77/' "${cp[0]}" > "$work/edited.bin"
expect 2 "edited.bin: damaged checkpoint: the header disagrees with the payload in 'step'" --restart "$work/edited.bin" --out "$work/r13"

# rkc at a spectral radius far beyond its stage limit (axisym at lambda = 1e-12: 216866 stages):
# numerical trouble at once, naming the radius, dt and the cure, not minutes of one step.
if [ "$solver" = axisym ]; then
  expect 3 "rkc step refused: the spectral radius estimate" "$case_file" "${tiny[@]}" --set fluid.viscosity_ratio=1e-12 \
    --set time.integrator=rkc --out "$work/stiff"
fi

# --overwrite removes the outputs of the earlier run that this one would not replace.
touch "$work/good/snapshots/meridian_t9.0000.csv" "$work/good/snapshots/trace_z0_t9.0000.csv" "$work/good/notes.txt"
mkdir -p "$work/good/last_good" && touch "$work/good/last_good_checkpoint.bin"
if "$bin" "$case_file" "${tiny[@]}" --set time.dt=0.0009765625 --set time.t_end=0.0009765625 --out "$work/good" \
     --overwrite --quiet && [ ! -e "$work/good/snapshots/meridian_t9.0000.csv" ] && [ ! -e "$work/good/snapshots/trace_z0_t9.0000.csv" ] &&
   [ ! -e "$work/good/last_good" ] && [ ! -e "$work/good/last_good_checkpoint.bin" ] && [ -e "$work/good/notes.txt" ] &&
   grep -q '"status": "complete"' "$work/good/summary.json"; then
  passed=$((passed + 1))
else
  failed=$((failed + 1))
  echo "FAIL: --overwrite left stale outputs or removed a file of the user's: $(ls -R "$work/good")"
fi
# A restart into another run's directory (--overwrite) removes that run's rows, snapshots and
# checkpoint: what is left there is the continued run's alone.
"$bin" "$case_file" "${tiny[@]}" --set time.dt=0.0009765625 --set time.t_end=0.0009765625 --out "$work/other" --quiet
touch "$work/other/snapshots/meridian_t8.0000.csv" "$work/other/snapshots/capsule_t8.0000.vtu"
if "$bin" --restart "$work/good/checkpoint.bin" --set time.t_end=0.001953125 --out "$work/other" --overwrite --quiet &&
   [ ! -e "$work/other/snapshots/meridian_t8.0000.csv" ] && [ ! -e "$work/other/snapshots/capsule_t8.0000.vtu" ] &&
   [ "$(wc -l < "$work/other/timeseries.csv")" -eq 4 ] && grep -q '"status": "complete"' "$work/other/summary.json"; then
  passed=$((passed + 1))
else
  failed=$((failed + 1))
  echo "FAIL: a restart into another run's directory kept that run's outputs: $(ls -R "$work/other")"
fi
echo "$(basename "$bin") bad invocations: $passed passed, $failed failed"
[ $failed -eq 0 ]
