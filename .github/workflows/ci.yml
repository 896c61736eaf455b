# Hosted CI: the same ./test.sh that .ci/run calls, on Debian 12 (the two commands' platform),
# run as root in a container. When the figure check finds changed figures, its diff folder
# (tres compare's page with base, new and diff pictures) is uploaded for the reviewer.
name: ci
on:
  push:
  pull_request:
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 90
    steps:
      - name: Tools the checkout needs
        run: apt-get update && apt-get install -y --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: ./test.sh (set-up, build, every test, figure check, check builds)
        run: ./test.sh
      - name: Upload the figure check's diff
        if: failure() && hashFiles('build/figure-check/diff/index.html') != ''
        uses: actions/upload-artifact@v4
        with:
          name: figure-diff
          path: build/figure-check/diff/
          if-no-files-found: ignore
