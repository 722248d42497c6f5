# Gates a controller repository with forcebench on GitLab CI. Copy this file to .gitlab-ci.yml
# of the repository that holds your controller plugin.
#
# It expects the layout of the forcebench CI tutorial (docs/tutorials/ci.md):
#   CMakeLists.txt, *.cc         the plugin, built against the installed forcebench package
#   scenarios/                   the runs: your controller beside the paper's controllers
#   ci/controller.baseline.json  made with `forcebench baseline`, committed
#   ci/claims.json               relations between the runs' metrics that must hold
# and two CI/CD variables (Settings > CI/CD > Variables; they override the empty values below):
#   FORCEBENCH_GIT  the URL to clone forcebench from
#   FORCEBENCH_REF  the forcebench tag or commit the baseline was made with
#
# The job builds forcebench from source in a Debian 12 container, installs it, builds the
# plugin, runs the controller contract and the scenarios with --plugin and checks the results
# against the baseline and the claims. The JUnit file shows in the merge request's test report;
# the report folder (JUnit XML, Markdown, HTML with a copy of every image it shows: the checked
# runs' contact sheets, failed runs first) is kept among the job's artifacts.
variables:
  FORCEBENCH_GIT: ""
  FORCEBENCH_REF: ""
  PREFIX: /opt/forcebench
  PLUGIN: build-plugin/libvd_admittance.so
  SCENARIOS: scenarios
  BASELINE: ci/controller.baseline.json
  CLAIMS: ci/claims.json

forcebench-gate:
  image: debian:12
  before_script:
    - apt-get update -qq
    - apt-get install -y -qq --no-install-recommends git ca-certificates
    - test -n "$FORCEBENCH_GIT" || { echo "set the CI/CD variable FORCEBENCH_GIT"; exit 1; }
    - git clone --quiet "$FORCEBENCH_GIT" /opt/forcebench-src
    - git -C /opt/forcebench-src checkout --quiet "${FORCEBENCH_REF:-HEAD}"
    - bash /opt/forcebench-src/scripts/setup.sh
    - bash /opt/forcebench-src/scripts/build.sh -DFB_BUILD_TESTS=OFF
    - cmake --install /opt/forcebench-src/build --prefix "$PREFIX" >/dev/null
    - export PATH="$PREFIX/bin:$PATH"
  script:
    - cmake -S . -B build-plugin -DCMAKE_PREFIX_PATH="$PREFIX" -DCMAKE_BUILD_TYPE=Release
    - cmake --build build-plugin -j"$(nproc)"
    - forcebench check-controller "$PLUGIN"
    - forcebench --plugin "$PLUGIN" run "$SCENARIOS" --out results
    - >-
      forcebench check results --baseline "$BASELINE" --claims "$CLAIMS" --brief
      --junit report/junit.xml --markdown report/summary.md --html report
  artifacts:
    when: always
    paths:
      - report/
    reports:
      junit: report/junit.xml
