#!/usr/bin/env bash
# Fails on any function over 80 lines in the sources and headers of estimator/, sim/, scenarios/,
# renders/, apps/ and python/ (the threshold is .clang-tidy's readability-function-size
# LineThreshold). A function's size is counted as clang-tidy's readability-function-size counts
# it, the line of the body's closing brace minus the line of its opening brace (the signature does
# not count), by scripts/function_sizes.py from universal-ctags' function table: a second for the
# tree instead of clang-tidy's 5 CPU minutes of parsing (Eigen's headers), and the same sizes
# (compared on every function over 20 lines: README, *Building*). Prints each function over
# the threshold as
#   FILE:LINE: FUNCTION (N lines)
# and exits 1 if there is any, 0 if there is none, 2 if it could not check.
#
#   scripts/check-function-size.sh [BUILD_DIR]   (BUILD_DIR is accepted and unused: no build is
#                                                 needed)
# $CHECK_FUNCTION_SIZE_SOURCES, a regular expression on the files' paths relative to the
# repository, narrows the files (e.g. 'sim/src/harness\.cpp$').
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
me="check-function-size"
for tool in ctags python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "$me: $tool not found (Debian packages universal-ctags, python3; scripts/install-deps.sh installs them)" >&2
    exit 2
  fi
done
if ! ctags --version 2>/dev/null | grep -q "Universal Ctags"; then
  echo "$me: $(command -v ctags) is not Universal Ctags (Debian package universal-ctags)" >&2
  exit 2
fi
threshold="$(sed -n '/readability-function-size.LineThreshold/{n;s/^ *value: *\([0-9]*\).*/\1/p}' \
  "$here/.clang-tidy")"
if [ -z "$threshold" ]; then
  echo "$me: no readability-function-size.LineThreshold value in $here/.clang-tidy" >&2
  exit 2
fi

cd "$here"
# the project's files: git's list in a checkout, else the folders' files
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- estimator sim scenarios renders apps python |
    grep -E '\.(cpp|hpp|h)$')
else
  mapfile -t files < <(find estimator sim scenarios renders apps python -type f \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
fi
if [ -n "${CHECK_FUNCTION_SIZE_SOURCES:-}" ]; then
  mapfile -t files < <(printf '%s\n' "${files[@]}" | grep -E "$CHECK_FUNCTION_SIZE_SOURCES" || true)
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "$me: no file to check" >&2
  exit 2
fi

status=0
report="$(python3 "$here/scripts/function_sizes.py" "$threshold" "${files[@]}")" || status=$?
if [ "$status" -gt 1 ]; then
  echo "$me: scripts/function_sizes.py failed (exit status $status)" >&2
  exit 2
fi
if [ -z "$report" ]; then
  echo "$me: no function over $threshold lines in ${#files[@]} files"
  exit 0
fi
echo "$report"
echo "$me: $(printf '%s\n' "$report" | wc -l) functions over the threshold ($threshold lines, readability-function-size.LineThreshold in .clang-tidy): split them into named stages" >&2
exit 1
