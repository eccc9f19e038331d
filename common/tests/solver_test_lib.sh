# Sourced by the solver shell tests: after the positional arguments the caller shifted off, an
# optional "--" and the overrides; a scratch directory removed on exit; fail(); the step 2^-10,
# exact in binary, so that t_end = k dt gives the same step for any k.
[ "${1:-}" = "--" ] && shift
overrides=("$@")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
dt=0.0009765625
