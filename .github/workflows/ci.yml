# forcebench's own CI: the project's test command, .ci/run (scripts/test.sh: set up, build, the
# sanitized tests, then every test under ctest), on a fresh checkout in a Debian 12 container.
name: ci

on:
  push:
  pull_request:

defaults:
  run:
    shell: bash

jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      - name: Tools the checkout needs
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends git ca-certificates

      - uses: actions/checkout@v4

      - name: Test
        run: |
          # The checkout belongs to another user than the container's root; git must still
          # read it (the build records the revision).
          git config --global --add safe.directory "$GITHUB_WORKSPACE"
          bash .ci/run
