#!/usr/bin/env bash
# The measured numbers of the docs site, made by one script: the pages docs/paper/*.md (the
# paper's suites, claims, tuned presets and sweeps) and docs/performance/index.md.
#
# usage: scripts/make_docs_results.sh simulate OUT     run what the paper pages report, into OUT
#        scripts/make_docs_results.sh render OUT [--check] [--diff]
#                                                       write docs/paper/ from OUT alone
#        scripts/make_docs_results.sh bench OUT        time the harness (OUT/bench/) and write
#                                                       docs/performance/index.md
#        scripts/make_docs_results.sh bench-page OUT   that page again from OUT/bench/
#        scripts/make_docs_results.sh check [GATE] [--diff]
#                                                       render --check on the gate's runs and
#                                                       report (default build/gate), with the
#                                                       cheap sweeps run here (ctest docs_results)
#        scripts/make_docs_results.sh all [OUT]        simulate, render, bench (default OUT: a
#                                                       temporary folder, removed after)
#
# OUT has the layout scripts/gate.sh leaves in build/gate (results/, report/), plus tuned/
# (the DAHI runs with preset tape-tuned), sweeps/ and figures/. render --check writes the pages
# to a temporary folder and prints one line per page that differs from the committed one (exit
# 1; --diff also prints the differences); figures are not compared. A block of a page whose
# input OUT lacks (the tuned runs, a sweep) is taken from the committed page unchecked.
# Environment: FORCEBENCH (default build/forcebench), JOBS for the sweeps (default 2).
set -euo pipefail
cd "$(dirname "$0")/.."
fb=$(realpath "${FORCEBENCH:-build/forcebench}")
jobs=${JOBS:-2}
# Debian's python3 (with python3-matplotlib for the figures) even when another comes first.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
suites=(paper-sim arm-sim paper-exp)

usage() {
  sed -n '5,16p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

step() {  # LABEL COMMAND...: runs it and prints its wall time
  local label=$1 t0=$SECONDS
  shift
  "$@"
  echo "== $label: $((SECONDS - t0)) s" >&2
}

# A run that diverges exits 1, and so does a claims check with a claim that fails: that is
# data here.
allow1() {
  local rc=0
  "$@" || rc=$?
  if [ "$rc" -gt 1 ]; then
    echo "make_docs_results: '$*' exited $rc" >&2
    exit "$rc"
  fi
}

run_suites() {  # OUT: the gate's runs and its check, in the gate's layout
  local out=$1 s
  for s in "${suites[@]}"; do
    allow1 "$fb" run "scenarios/$s/" --out "$out/results" -q >"$out/report/$s-summary.txt"
  done
}

check_claims() {  # OUT: the claims files (and the baselines, as the gate checks them)
  local out=$1 s args=()
  for s in "${suites[@]}"; do
    args+=(--baseline "scenarios/baselines/$s.baseline.json" --claims "scenarios/$s/claims.json")
  done
  allow1 "$fb" check "$out/results" "${args[@]}" --brief --markdown "$out/report/summary.md" \
    >"$out/report/check.txt"
}

run_tuned() {  # OUT: the experiment suite's DAHI runs with the tuned presets, both modes at once
  local out=$1 mode pids=()
  mkdir -p "$out/tuned/results"
  for mode in exp recip; do
    "$fb" run scenarios/paper-exp/ --only "*-dahi-$mode" --out "$out/tuned/results" -q \
      --no-key-frames --set /control/controller/preset=tape-tuned \
      >"$out/tuned/$mode-summary.txt" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p"; done
  "$py" scripts/tape_claims.py "$out/tuned/results" >"$out/tuned/tape_claims.txt"
}

run_sweep() {  # OUT NAME: exit 0 expected; a sweep whose points diverge by design declares it
  local out=$1 name=$2 rc=0
  mkdir -p "$out/sweeps"
  "$fb" sweep "scenarios/sweeps/$name.json" -j "$jobs" --out "$out/sweeps" \
    >"$out/sweeps/$name.log" 2>&1 || rc=$?
  if [ "$rc" -ne 0 ]; then
    tail -n 5 "$out/sweeps/$name.log" >&2
    echo "make_docs_results: sweep $name exited $rc" >&2
    exit "$rc"
  fi
}

preset_mark() {  # OUT RUN MODE: plot_sweep.py's --mark for the preset the suite's run used
  "$py" -c 'import json, sys
c = json.load(open(sys.argv[1]))["control"]["controller"]
print("*%s:%g,%g" % (sys.argv[2], c["alpha_per_N"], c["beta_s_per_N"]))' \
    "$1/results/$2/scenario.resolved.json" "$3"
}

figures() {  # OUT
  local out=$1 f=$1/figures r
  mkdir -p "$f" "$out/tuned/compare"
  # shellcheck disable=SC2086  # the patterns expand to the run folders
  {
    "$py" scripts/plot_runs.py "$f/sim-plane-contact.png" $out/results/sim-slider-plane-* \
      --title "slider on the plane: contact stage" --t0 0 --t1 1
    "$py" scripts/plot_runs.py "$f/sim-sine.png" $out/results/sim-slider-sine-* \
      --title "slider on the sine surface"
    "$py" scripts/plot_runs.py "$f/arm-sine.png" $out/results/sim-arm-sine-* \
      --title "arm on the sine surface"
    "$py" scripts/plot_runs.py "$f/exp-clamped.png" $out/results/exp-clamped-* \
      --title "arm on the clamped tape"
    "$py" scripts/plot_runs.py "$f/exp-elastic.png" $out/results/exp-elastic-* \
      --title "arm on the tape, elastic support"
    "$py" scripts/plot_runs.py "$f/exp-moving-elastic.png" $out/results/exp-moving-elastic-* \
      --title "arm on the tape, moving elastic support"
  }
  # The tuned runs have the suite's names: linked under names that say their preset.
  for r in exp-clamped-dahi-exp exp-clamped-dahi-recip; do
    ln -sfn "$(realpath "$out/results/$r")" "$out/tuned/compare/$r"
    ln -sfn "$(realpath "$out/tuned/results/$r")" "$out/tuned/compare/$r-tape-tuned"
  done
  "$py" scripts/plot_runs.py "$f/exp-tuned-clamped.png" "$out"/tuned/compare/* \
    --title "DAHI on the clamped tape: paper-exp and tape-tuned presets, contact stage" \
    --t0 0 --t1 20
  cp "$out/results/sim-slider-plane-dahi-exp/contact_sheet.png" "$f/sim-contact-sheet.png"
  cp "$out/results/sim-arm-sine-dahi-exp/contact_sheet.png" "$f/arm-contact-sheet.png"
  cp "$out/results/exp-clamped-dahi-exp/contact_sheet.png" "$f/exp-contact-sheet.png"
  "$py" scripts/plot_sweep.py "$out/sweeps/sigma-map" "$f/studies-sigma-map.png" \
    --metric max_abs_err_N --eq42 >/dev/null
  local marks=(--mark "$(preset_mark "$out" sim-slider-plane-dahi-recip recip)"
    --mark "$(preset_mark "$out" sim-slider-plane-dahi-exp exp)")
  for r in overshoot_pct:overshoot rmse_N:rmse; do
    "$py" scripts/plot_sweep.py "$out/sweeps/dahi-map" "$f/studies-dahi-${r#*:}.png" \
      --metric "${r%%:*}" --pareto "${marks[@]}" >/dev/null
  done
  "$py" scripts/plot_sweep.py "$out/sweeps/monte-carlo" "$f/studies-monte-carlo.png" >/dev/null
}

simulate() {  # OUT
  local out=$1 t0=$SECONDS
  rm -rf "$out/results" "$out/report" "$out/tuned" "$out/sweeps" "$out/figures"
  mkdir -p "$out/results" "$out/report"
  step "the three suites (54 runs)" run_suites "$out"
  step "the claims check" check_claims "$out"
  tail -n 2 "$out/report/check.txt" >&2
  step "the tuned tape presets (6 runs)" run_tuned "$out"
  tail -n 1 "$out/tuned/tape_claims.txt" >&2
  local s
  for s in dahi-map sigma-map monte-carlo; do step "sweep $s" run_sweep "$out" "$s"; done
  step "the figures" figures "$out"
  echo "== simulate: $((SECONDS - t0)) s in all, into $out" >&2
}

render() {  # OUT [--check] [--diff]
  local out=$1 check=0 diff=() rc=0
  shift
  while [ $# -gt 0 ]; do
    case $1 in
      --check) check=1 ;;
      --diff) diff=(--diff) ;;
      *) usage ;;
    esac
    shift
  done
  [ -d "$out" ] || { echo "make_docs_results: $out: no such folder" >&2; exit 2; }
  if [ "$check" -eq 1 ]; then
    local tmp
    tmp=$(mktemp -d)
    "$py" scripts/docs_results.py render "$out" docs --check "$tmp" "${diff[@]}" || rc=$?
    rm -rf "$tmp"
    return "$rc"
  fi
  "$py" scripts/docs_results.py render "$out" docs
}

bench_page() {  # OUT
  "$py" scripts/docs_results.py bench "$1" docs
}

bench() {  # OUT: the three default runs, seven rounds each (under a minute on the slider and
  # arm, the tape's 22 s run most of it)
  local out=$1 cmd=(build/forcebench bench --rounds 7)
  mkdir -p "$out/bench"
  local model
  model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
  "$fb" "${cmd[@]:1}" --json "$out/bench/bench.json" >"$out/bench/table.txt"
  local dirty=no
  [ -z "$(git status --porcelain --untracked-files=no)" ] || dirty=yes
  "$py" -c 'import json, sys
keys = ["command", "commit", "dirty", "nproc", "cpu", "date"]
json.dump(dict(zip(keys, sys.argv[1:7])), open(sys.argv[7], "w"), indent=1)' \
    "${cmd[*]}" "$(git rev-parse --short HEAD)" "$dirty" "$(nproc)" "${model:-unknown CPU}" \
    "$(date -u +%Y-%m-%d)" "$out/bench/stamp.json"
  cat "$out/bench/table.txt" >&2
  bench_page "$out"
}

check() {  # [GATE] [--diff]: the gate's 54 runs and check report, and the two cheap sweeps
  local gate=build/gate tmp rc=0
  if [ $# -gt 0 ] && [ "$1" != --diff ]; then
    gate=$1
    shift
  fi
  for d in results report; do
    [ -d "$gate/$d" ] || { echo "make_docs_results: $gate/$d: missing (run the gate)" >&2; exit 2; }
  done
  tmp=$(mktemp -d)
  ln -s "$(realpath "$gate/results")" "$tmp/results"
  ln -s "$(realpath "$gate/report")" "$tmp/report"
  run_sweep "$tmp" sigma-map
  run_sweep "$tmp" dahi-map
  render "$tmp" --check "$@" || rc=$?
  rm -rf "$tmp"
  return "$rc"
}

[ $# -ge 1 ] || usage
verb=$1
shift
case $verb in
  simulate) [ $# -eq 1 ] || usage; simulate "$1" ;;
  render) [ $# -ge 1 ] || usage; render "$@" ;;
  bench) [ $# -eq 1 ] || usage; step "bench" bench "$1" ;;
  bench-page) [ $# -eq 1 ] || usage; bench_page "$1" ;;
  check) [ $# -le 2 ] || usage; check "$@" ;;
  all)
    out=${1:-}
    keep=1
    if [ -z "$out" ]; then out=$(mktemp -d); keep=0; fi
    simulate "$out"
    render "$out"
    step "bench" bench "$out"
    if [ "$keep" -eq 0 ]; then rm -rf "$out"; fi
    ;;
  *) usage ;;
esac
