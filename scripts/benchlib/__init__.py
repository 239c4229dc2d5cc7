"""The parts of scripts/bench, the benchmark of `meshbrep extract` (and `remesh`):

  inputs  the generated inputs: the part (STL) and the inclusions (MSH 2.2 and 4.1), by the script's
          own generator or by Gmsh, cached with a manifest; the Morton-ordered copy and the reuse
          distances of an STL
  runs    running meshbrep, the floor programs and Gmsh under /usr/bin/time: timed runs, medians,
          the parsers of the programs' report lines
  report  the figures as the JSON report, the Markdown tables and the docs page

scripts/bench reads the command line and runs them in turn; scripts/bench-remesh uses the parser of
`remesh`'s report lines.
"""
import os

# The repository: input paths in the report are given relative to it.
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The executable a Gmsh worker runs in (`scripts/bench _worker NAME ARGS`, under --gmsh-python).
ENTRY = os.path.join(ROOT, "scripts", "bench")
