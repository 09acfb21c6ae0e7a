# GitHub Classroom autograding for gfxlab. Copy this file into the student template repository as
# .github/workflows/gfxlab-autograde.yml, and set the repository variable GFXLAB_INSTRUCTOR_REPO to
# the instructor's repository (framework, stubs and goldens; no solutions/), readable with the secret
# GFXLAB_INSTRUCTOR_TOKEN. The student's repository only supplies its assignments/ files: the framework
# and the goldens come from the instructor's repository, and classroom/grade.sh grades exactly as
# Gradescope's run_autograder does (the grader links no student code; every check runs sandboxed).
name: gfxlab autograde
on: [push, workflow_dispatch]
permissions:
  contents: read
jobs:
  grade:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    steps:
      - name: Tools the checkout needs
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates python3
      - name: The student's repository
        uses: actions/checkout@v4
        with:
          path: submission
      - name: The instructor's tree
        uses: actions/checkout@v4
        with:
          repository: ${{ vars.GFXLAB_INSTRUCTOR_REPO }}
          token: ${{ secrets.GFXLAB_INSTRUCTOR_TOKEN }}
          path: source
      - name: Grade
        env:
          SOURCE: ${{ github.workspace }}/source
          SUBMISSION: ${{ github.workspace }}/submission
          OUT: ${{ github.workspace }}/gfxlab-results
        run: bash source/classroom/grade.sh
      - name: Results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: gfxlab-results
          path: gfxlab-results/
