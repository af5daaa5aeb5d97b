#!/usr/bin/env bash
# Runs a few GL tests of TEST_GPU with EGL broken on purpose (glvnd pointed at a vendor file that
# does not exist) and checks what a missing context does: with CI=1 the tests fail and say why,
# without CI they skip with the reason and the run passes.
# Usage: check_gl_requirement.sh TEST_GPU 0|1
set -u
exe=$1 ci=$2
filter='GlRequirement.*:GpuDebug.*'
if [[ $ci == 1 ]]; then
  out=$(CI=1 __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json "$exe" \
        --gtest_filter="$filter" 2>&1)
else
  out=$(env -u CI __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl_vendor.json "$exe" \
        --gtest_filter="$filter" 2>&1)
fi
rc=$?
fail() { printf '%s\n----\n%s\n' "check_gl_requirement: $1" "$out"; exit 1; }
if [[ $ci == 1 ]]; then
  (( rc != 0 )) || fail "CI=1 without EGL: the run passed (exit 0)"
  grep -q 'No headless GL context could be made' <<<"$out" || fail "no explanation"
  grep -q 'CI is set and a headless GL context is missing' <<<"$out" || fail "no one-line reason"
  grep -q '^\[  SKIPPED \]' <<<"$out" && fail "CI=1 without EGL: tests skipped"
else
  (( rc == 0 )) || fail "without CI and EGL: the run failed (exit $rc)"
  grep -q '^\[  SKIPPED \]' <<<"$out" || fail "without CI and EGL: nothing skipped"
  grep -q '^\[  FAILED  \]' <<<"$out" && fail "without CI and EGL: tests failed"
fi
echo "check_gl_requirement: CI=$ci behaves (exit $rc)"
