#!/usr/bin/env bash
# tests/reproduce_render.sh BIN_DIR SOURCE_DIR: deploy/reproduce.sh's render step (section 1's
# figures and RESULTS.md, `--render RUN`) on the recorded quick run tests/data/results, with the
# binaries of BIN_DIR, leaves docs/ as it was (every file's content and mtime) and writes where
# it says: by default into the quick run's own directory, with --out into the folder named,
# and a full run's by default into docs/.
# Issue 34: a quick reproduction used to replace the committed docs/RESULTS.md and
# docs/figures/. The script runs from a copy of deploy/ and docs/, so that a failure spoils
# the copy, not the checkout; the checkout's docs/ is compared too.
set -euo pipefail
bin=$1 source=$2
work=$(mktemp -d -t vbrl-reproduce-render.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "reproduce_render: FAIL: $*" >&2; exit 1; }

# docs_state CHECKOUT: every file under CHECKOUT/docs/ with its modification time and SHA-256.
docs_state() {
  (cd "$1/docs" && find . -type f -printf '%p %T@\n' | sort && find . -type f -print0 | sort -z | xargs -0 sha256sum)
}
# check_rendered DIR: DIR/RESULTS.md (with section 14's co-learning) and DIR/figures/exp1_*.png and
# exp14_colearning.png written by this run.
check_rendered() {
  local dir=$1 figure
  [[ -s $dir/RESULTS.md && $dir/RESULTS.md -nt $work/stamp ]] || fail "no fresh $dir/RESULTS.md"
  grep -q '^# ' "$dir/RESULTS.md" || fail "$dir/RESULTS.md has no title"
  grep -qF "**Learning against each other.**" "$dir/RESULTS.md" || fail "$dir/RESULTS.md has no co-learning in section 14"
  for figure in exp1_success_vs_episodes exp1_success_vs_walltime exp14_colearning; do
    [[ -s $dir/figures/$figure.png && $dir/figures/$figure.png -nt $work/stamp ]] || fail "no fresh $dir/figures/$figure.png"
  done
}

checkout=$work/checkout
mkdir -p "$checkout"
cp -a "$source/deploy" "$source/docs" "$checkout/"
cp -r "$source/tests/data/results" "$work/run"
before=$(docs_state "$checkout")
before_source=$(docs_state "$source")
touch "$work/stamp"
sleep 0.01  # mtimes after the stamp are the run's

# The quick run's default: its own directory.
VBRL_REPRO_BIN=$bin "$checkout/deploy/reproduce.sh" --render "$work/run" >"$work/quick.log" 2>&1 ||
  { cat "$work/quick.log" >&2; fail "reproduce.sh --render (quick run) failed"; }
check_rendered "$work/run"
grep -q "in $work/run/" "$work/quick.log" || fail "the run does not say where its output went: $(tail -n 1 "$work/quick.log")"

# --out names another folder (a relative one is the caller's).
(cd "$work" && VBRL_REPRO_BIN=$bin "$checkout/deploy/reproduce.sh" --render run --out elsewhere) >"$work/out.log" 2>&1 ||
  { cat "$work/out.log" >&2; fail "reproduce.sh --render --out failed"; }
check_rendered "$work/elsewhere"

after=$(docs_state "$checkout")
[[ $before == "$after" ]] || fail "docs/ changed: $(diff <(echo "$before") <(echo "$after") | head -n 10)"

# A full run's default is docs/ (of the copy): it replaces RESULTS.md and the exp*.png figures.
cp -r "$source/tests/data/results" "$work/full-run"
sed -i 's/^mode=quick$/mode=full/' "$work/full-run/manifest.txt"
VBRL_REPRO_BIN=$bin "$checkout/deploy/reproduce.sh" --render "$work/full-run" >"$work/full.log" 2>&1 ||
  { cat "$work/full.log" >&2; fail "reproduce.sh --render (full run) failed"; }
check_rendered "$checkout/docs"
[[ ! -e $work/full-run/RESULTS.md ]] || fail "a full run wrote RESULTS.md into its run directory too"

[[ $before_source == "$(docs_state "$source")" ]] || fail "the checkout's docs/ changed"
echo "reproduce_render: docs/ untouched by a quick run and by --out, replaced by a full run"
