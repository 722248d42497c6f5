# Gates a controller repository with forcebench on GitHub Actions. Copy this file to
# .github/workflows/forcebench.yml of the repository that holds your controller plugin.
#
# It expects the layout of the forcebench CI tutorial (docs/tutorials/ci.md):
#   CMakeLists.txt, *.cc         the plugin, built against the installed forcebench package
#   scenarios/                   the runs: your controller beside the paper's controllers
#   ci/controller.baseline.json  made with `forcebench baseline`, committed
#   ci/claims.json               relations between the runs' metrics that must hold
# and two repository variables (Settings > Secrets and variables > Actions > Variables):
#   FORCEBENCH_GIT  the URL to clone forcebench from
#   FORCEBENCH_REF  the forcebench tag or commit the baseline was made with
#
# The job builds forcebench from source in a Debian 12 container, installs it, builds the
# plugin, runs the controller contract and the scenarios with --plugin, checks the results
# against the baseline and the claims, writes the Markdown report to the job summary and
# uploads the report folder (JUnit XML, Markdown, HTML with a copy of every image it shows: the
# checked runs' contact sheets, failed runs first).
name: forcebench

on:
  push:
  pull_request:

env:
  FORCEBENCH_GIT: ${{ vars.FORCEBENCH_GIT }}
  FORCEBENCH_REF: ${{ vars.FORCEBENCH_REF }}
  PREFIX: /opt/forcebench
  PLUGIN: build-plugin/libvd_admittance.so
  SCENARIOS: scenarios
  BASELINE: ci/controller.baseline.json
  CLAIMS: ci/claims.json

defaults:
  run:
    shell: bash

jobs:
  gate:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: Tools the checkout needs
        run: |
          apt-get update -qq
          apt-get install -y -qq --no-install-recommends git ca-certificates

      - uses: actions/checkout@v4

      - name: Build and install forcebench
        run: |
          test -n "$FORCEBENCH_GIT" || { echo "set the repository variable FORCEBENCH_GIT"; exit 1; }
          git clone --quiet "$FORCEBENCH_GIT" /opt/forcebench-src
          git -C /opt/forcebench-src checkout --quiet "${FORCEBENCH_REF:-HEAD}"
          bash /opt/forcebench-src/scripts/setup.sh
          bash /opt/forcebench-src/scripts/build.sh -DFB_BUILD_TESTS=OFF
          cmake --install /opt/forcebench-src/build --prefix "$PREFIX" >/dev/null
          echo "$PREFIX/bin" >> "$GITHUB_PATH"

      - name: Build the controller plugin
        run: |
          cmake -S . -B build-plugin -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release
          cmake --build build-plugin -j"$(nproc)"

      - name: Controller contract
        run: forcebench check-controller "$PLUGIN"

      - name: Run the scenarios
        run: forcebench --plugin "$PLUGIN" run "$SCENARIOS" --out results

      - name: Check against the baseline and the claims
        run: |
          forcebench check results --baseline "$BASELINE" --claims "$CLAIMS" --brief \
            --junit report/junit.xml --markdown report/summary.md --html report

      - name: Job summary
        if: always()
        run: |
          if [ -f report/summary.md ]; then cat report/summary.md >> "$GITHUB_STEP_SUMMARY"; fi

      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: forcebench-report
          path: report/
          if-no-files-found: ignore
