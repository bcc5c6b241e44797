# SPDX-License-Identifier: Apache-2.0
# Shared by the integration test scripts (bash): pass/fail bookkeeping and the closing line.
# check NAME STATUS DETAIL -- counts a check (STATUS 0 = pass) and prints DETAIL on failure;
# finish -- prints "N passed, M failed" and returns non-zero if anything failed.
passed=0
failed=0
check() {
  if [ "$2" -eq 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1: $3"; fi
}
finish() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
