#!/usr/bin/env bash
# The dependency graph of the project's own library targets, made from the build: CMake's
# --graphviz output (libraries only: no tests, benchmarks, executables or external packages),
# reduced to its transitive reduction (an edge a -> c is left out when a -> b -> c), drawn
# with Graphviz's dot, and checked against the layering of docs/architecture.md (which edges
# run against it is printed). Writes docs/images/targets.dot and docs/images/targets.svg.
#
#   scripts/target_graph.sh [BUILD_DIR]   (default: a temporary configure-only directory)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$(mktemp -d)}"
mkdir -p "$build"
cat > "$build/CMakeGraphVizOptions.cmake" <<'OPTS'
set(GRAPHVIZ_GRAPH_NAME "tts_targets")
set(GRAPHVIZ_EXECUTABLES OFF)
set(GRAPHVIZ_EXTERNAL_LIBS OFF)
set(GRAPHVIZ_INTERFACE_LIBS ON)
set(GRAPHVIZ_GENERATE_PER_TARGET OFF)
set(GRAPHVIZ_GENERATE_DEPENDERS OFF)
set(GRAPHVIZ_IGNORE_TARGETS "_test$;_bench$;_fuzzer$;^gtest;^gmock;^benchmark")
OPTS
cmake -S "$here" -B "$build" --graphviz="$build/targets.dot" > /dev/null
python3 - "$here" "$build/targets.dot" <<'PY'
import re, subprocess, sys, pathlib
here, dot = pathlib.Path(sys.argv[1]), sys.argv[2]
# Each target's top folder, from where tts_library / tts_interface_library declares it.
folder = {}
for cm in here.rglob("CMakeLists.txt"):
    rel = cm.relative_to(here)
    if rel.parts[0] in ("build", "third_party", "tests", "benchmarks", "fuzz"): continue
    for m in re.finditer(r"tts_(?:interface_)?library\(\s*(\w+)", cm.read_text()):
        folder[m.group(1)] = rel.parts[0] if len(rel.parts) > 1 else "."
full = open(dot).read()
label = dict(re.findall(r'"(node\d+)" \[ label\s*=\s*"([^"]+)"', full))
def edges_of(text): return {(label[a], label[b]) for a, b in re.findall(r'"?\b(node\d+)"?\s*->\s*"?(node\d+)\b', text)}
every = edges_of(full)
edges = edges_of(subprocess.run(["tred", dot], capture_output=True, text=True, check=True).stdout)
# What each folder may use (docs/architecture.md, after ARCHITECTURE §3); the simulator's
# targets are robots/ but not for controllers.
may = {"common": {"common"}, "robots": {"robots", "common"}, "metrics": {"metrics", "common"},
       "scenarios": {"scenarios", "robots", "common"},
       "controllers": {"controllers", "robots", "common"},
       "harness": {"harness", "scenarios", "controllers", "metrics", "robots", "common"}}
simulator = {"tts_bullet_robot", "tts_sim_backend"}
colour = {"common": "#e8f0fe", "robots": "#e6f4ea", "scenarios": "#fef7e0", "controllers": "#fce8e6",
          "metrics": "#f3e8fd", "harness": "#eeeeee"}
# Checked on every edge; drawn reduced, plus every edge against the layering (in red).
bad = []
for a, b in sorted(every):
    fa, fb = folder.get(a, "?"), folder.get(b, "?")
    if fb not in may.get(fa, set()) or (fa == "controllers" and b in simulator): bad.append((a, b))
edges |= set(bad)
out = ['digraph "tts_targets" {', '  rankdir="BT";', '  node [shape=box, style=filled, fontname="sans-serif", fontsize=11];']
for f in sorted(set(folder.values())):
    out.append(f'  subgraph "cluster_{f}" {{ label="{f}/"; fontname="sans-serif"; style=rounded;')
    for t in sorted(t for t in label.values() if folder.get(t) == f):
        out.append(f'    "{t}" [fillcolor="{colour.get(f, "white")}"];')
    out.append("  }")
for a, b in sorted(edges):
    out.append(f'  "{a}" -> "{b}"' + (' [color=red, penwidth=2]' if (a, b) in bad else '') + ';')
out.append("}")
(here / "docs/images/targets.dot").write_text("\n".join(out) + "\n")
print(f"{len(label)} targets, {len(edges)} edges after reduction; against the layering: "
      + (", ".join(f"{a} -> {b}" for a, b in bad) if bad else "none"))
PY
dot -Tsvg "$here/docs/images/targets.dot" -o "$here/docs/images/targets.svg"
echo "wrote docs/images/targets.dot and docs/images/targets.svg"
