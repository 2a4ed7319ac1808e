#!/usr/bin/env python3
"""check-layers: the architecture the build enforces (README.md "Layout").

The layer table of README.md's "Layout" section is the one source of truth: each row is a layer,
its folders, and what it may use (lower layers, whose own "may use" it inherits, and the
external libraries its own files include, which are not inherited; "everything" = every library
layer and every library they name). This script checks, and prints one line per problem:

  - every `#include "..."` of a project header under engine/, heuristics/, parallel/,
    instances/, experiments/, tools/ and tests/ ("FILE:LINE: includes X: layer A may not use
    layer B"), and every `#include <...>` of an external library the table knows;
  - that every folder holding C++ files is in exactly one layer, every named folder exists, and
    the layers form a DAG;
  - that CMakeLists.txt declares the same layers: one `mrcr_layer(mrcr_<layer> ... FOLDERS ...
    DEPS ...)` per library layer, with the same folders, lower layers and libraries.

Exit 0 when all agree, 1 when something does not, 2 when README.md or CMakeLists.txt cannot be
read as described. Python 3 standard library only (it runs in ctest as `layers:includes`).

Usage: tools/scripts/check-layers.py [--root DIR]
"""
import argparse
import os
import re
import sys

# The external libraries the table may name: the include prefixes that mean the library (a
# header `<p...>` for a prefix ending in "/", exactly `<p>` otherwise) and its CMake target.
LIBRARIES = {
    "Boost": (("boost/",), "Boost::boost"),
    "TBB": (("tbb/", "oneapi/tbb"), "TBB::tbb"),
    "Eigen": (("Eigen/", "unsupported/Eigen/"), "Eigen3::Eigen"),
    "json": (("nlohmann/",), "nlohmann_json::nlohmann_json"),
    "Threads": (("thread",), "Threads::Threads"),  # std::thread: links Threads::Threads
    "CLI11": (("CLI/",), "CLI11::CLI11"),
    "Catch2": (("catch2/",), "Catch2::Catch2"),
}
CHECKED_ROOTS = ("engine", "heuristics", "parallel", "instances", "experiments", "tools", "tests")
CPP_SUFFIXES = (".cpp", ".hpp", ".h", ".cc")
# Headers made at build time (not in the source tree), and what makes them.
GENERATED = {"instances/viewer/ViewerAssets.hpp": "cmake/EmbedText.cmake"}
EVERYTHING = "everything"
INCLUDE = re.compile(r'\s*#\s*include\s*([<"])([^>"]+)[>"]')


class InputProblem(Exception):
    """README.md or CMakeLists.txt is not in the form this script reads (exit code 2)."""


class TableProblem(Exception):
    """The table itself is wrong (reported in `problems`): nothing is checked against it."""


class Layer:
    def __init__(self, name, line):
        self.name, self.line = name, line
        self.folders, self.uses, self.libraries = [], [], set()
        self.everything = False


def table_cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def names(cell):
    return [t.strip().strip("`").strip() for t in cell.split(",") if t.strip()]


def read_layer_table(readme_path, problems):
    with open(readme_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    try:
        start = lines.index("## Layout")
    except ValueError:
        raise InputProblem(f"{readme_path}: no \"## Layout\" section")
    row = next((i for i in range(start, len(lines)) if lines[i].startswith("|")), None)
    if row is None:
        raise InputProblem(f"{readme_path}:{start + 1}: the Layout section has no table")
    header = table_cells(lines[row])
    wanted = ["layer", "folders", "what lives there", "may use"]
    if header != wanted:
        raise InputProblem(f"{readme_path}:{row + 1}: the Layout table's columns are {header}, "
                           f"expected {wanted}")
    layers = {}
    for i in range(row + 2, len(lines)):
        if not lines[i].startswith("|"):
            break
        where = f"{readme_path}:{i + 1}"
        cells = table_cells(lines[i])
        if len(cells) != len(wanted):
            raise InputProblem(f"{where}: {len(cells)} cells, expected {len(wanted)} "
                               "(a '|' inside a cell?)")
        name = cells[0].strip("`")
        if not re.fullmatch(r"[a-z]+", name):
            raise InputProblem(f"{where}: layer name \"{name}\" is not one lowercase word")
        if name in layers:
            problems.append(f"{where}: layer {name} is also in line {layers[name].line}")
        layer = Layer(name, i + 1)
        layer.folders = names(cells[1])
        for use in names(cells[3]):
            if use == EVERYTHING:
                layer.everything = True
            elif use in LIBRARIES:
                layer.libraries.add(use)
            else:
                layer.uses.append(use)  # a layer, checked once every row is read
        layers[name] = layer
    if not layers:
        raise InputProblem(f"{readme_path}:{row + 1}: the Layout table has no rows")
    return layers


def check_table(layers, root, readme, problems):
    """The table itself: known layer names, a DAG, each folder existing and in one layer."""
    for layer in layers.values():
        for use in layer.uses:
            if use not in layers:
                problems.append(f"{readme}:{layer.line}: layer {layer.name} may use \"{use}\", "
                                f"which is neither a layer nor one of {sorted(LIBRARIES)}")
            elif layers[use].everything:
                problems.append(f"{readme}:{layer.line}: layer {layer.name} may use {use}, "
                                "an executables layer")
    state = {}

    def visit(name, path):
        if state.get(name) == "done":
            return
        if state.get(name) == "open":
            cycle = path[path.index(name):] + [name]
            problems.append(f"{readme}:{layers[name].line}: layer cycle {' -> '.join(cycle)}")
            return
        state[name] = "open"
        for use in layers[name].uses:
            if use in layers:
                visit(use, path + [name])
        state[name] = "done"

    for name in layers:
        visit(name, [])
    owner = {}
    for layer in layers.values():
        for folder in layer.folders:
            if folder in owner:
                problems.append(f"{readme}:{layer.line}: folder {folder} is in layer "
                                f"{owner[folder]} and layer {layer.name}")
            owner[folder] = layer.name
            if not os.path.isdir(os.path.join(root, folder)):
                problems.append(f"{readme}:{layer.line}: folder {folder} of layer {layer.name} "
                                "does not exist")
    return owner


def closure(layers):
    """Each layer's usable layers (itself included) and usable libraries."""
    libraries_layers = [l for l in layers.values() if not l.everything]
    below = {}

    def reach(name, seen):
        if name in below:
            return below[name]
        if name in seen or name not in layers:
            return set()  # a cycle or an unknown name, reported by check_table
        result = {name}
        for use in layers[name].uses:
            result |= reach(use, seen | {name})
        below[name] = result
        return result

    allowed = {}
    for layer in layers.values():
        if layer.everything:
            usable = {l.name for l in libraries_layers} | {layer.name}
            libraries = set(layer.libraries).union(*(l.libraries for l in libraries_layers))
        else:
            usable, libraries = reach(layer.name, set()), layer.libraries
        allowed[layer.name] = (usable, libraries)
    return allowed


def library_of(header):
    for library, (prefixes, _) in LIBRARIES.items():
        for p in prefixes:
            if (header.startswith(p) if p.endswith("/") else header == p):
                return library
    return None  # the standard library, POSIX, or a library the table does not police


def check_includes(layers, owner, root, problems):
    allowed = closure(layers)

    def layer_of(rel_path):  # a file belongs to its own folder's layer, not to a parent's
        return owner.get(os.path.dirname(rel_path))

    for top in CHECKED_ROOTS:
        for dirpath, dirnames, filenames in os.walk(os.path.join(root, top)):
            dirnames.sort()
            for filename in sorted(filenames):
                if not filename.endswith(CPP_SUFFIXES):
                    continue
                path = os.path.join(dirpath, filename)
                rel = os.path.relpath(path, root)
                layer = layer_of(rel)
                if layer is None:
                    problems.append(f"{rel}: folder {os.path.dirname(rel)} is in no layer of "
                                    "README.md's Layout table")
                    continue
                usable, libraries = allowed[layer]
                with open(path, encoding="utf-8", errors="replace") as f:
                    for number, text in enumerate(f, 1):
                        m = INCLUDE.match(text)
                        if not m:
                            continue
                        kind, header = m.groups()
                        where = f"{rel}:{number}"
                        if kind == "<":
                            library = library_of(header)
                            if library and library not in libraries:
                                problems.append(f"{where}: includes <{header}>: layer {layer} "
                                                f"may not use {library}")
                            continue
                        # A quoted include is looked up beside the file first, then at the root.
                        beside = os.path.relpath(os.path.join(os.path.dirname(path), header), root)
                        if os.path.isfile(os.path.join(root, beside)):
                            target = beside
                        elif os.path.isfile(os.path.join(root, header)) or header in GENERATED:
                            target = os.path.normpath(header)
                        else:
                            problems.append(f"{where}: includes {header}: no such project header")
                            continue
                        target_layer = layer_of(target)
                        if target_layer is None:
                            problems.append(f"{where}: includes {header}: its folder "
                                            f"{os.path.dirname(target)} is in no layer")
                        elif target_layer not in usable:
                            problems.append(f"{where}: includes {header}: layer {layer} may not "
                                            f"use layer {target_layer}")


def read_cmake_layers(cmake_path):
    """Every mrcr_layer(...) call: name -> (line, folders, deps)."""
    with open(cmake_path, encoding="utf-8") as f:
        text = f.read()
    calls = {}
    for m in re.finditer(r"^\s*mrcr_layer\(([^)]*)\)", text, re.MULTILINE):
        line = text.count("\n", 0, m.start()) + 1
        words = re.sub(r"#[^\n]*", "", m.group(1)).split()
        if not words:
            raise InputProblem(f"{cmake_path}:{line}: mrcr_layer() without a name")
        name, lists, key = words[0], {"FOLDERS": [], "DEPS": []}, None
        for w in words[1:]:
            if w in lists:
                key = w
            elif w == "WHOLE_ARCHIVE":
                key = None
            elif key is None:
                raise InputProblem(f"{cmake_path}:{line}: mrcr_layer({name}): \"{w}\" before "
                                   "FOLDERS or DEPS")
            else:
                lists[key].append(w)
        calls[name] = (line, lists["FOLDERS"], lists["DEPS"])
    return calls


def check_cmake(layers, cmake_path, readme, problems):
    rel = os.path.basename(cmake_path)
    calls = read_cmake_layers(cmake_path)
    target_library = {target: library for library, (_, target) in LIBRARIES.items()}
    for layer in layers.values():
        target = f"mrcr_{layer.name}"
        if layer.everything:
            if target in calls:
                problems.append(f"{rel}:{calls[target][0]}: mrcr_layer({target}): layer "
                                f"{layer.name} is an executables layer ({readme}:{layer.line})")
            continue
        if target not in calls:
            problems.append(f"{rel}: no mrcr_layer({target} ...) for layer {layer.name} "
                            f"({readme}:{layer.line})")
            continue
        line, folders, deps = calls[target]
        where = f"{rel}:{line}: mrcr_layer({target})"
        if folders != layer.folders:
            problems.append(f"{where}: FOLDERS {' '.join(folders)}, but the table says "
                            f"{' '.join(layer.folders)}")
        uses, libraries = [], set()
        for dep in deps:
            if dep in target_library:
                libraries.add(target_library[dep])
            elif dep.startswith("mrcr_"):
                uses.append(dep[len("mrcr_"):])
            else:
                problems.append(f"{where}: DEPS {dep} is neither a layer nor one of "
                                f"{sorted(target_library)}")
        if sorted(uses) != sorted(layer.uses):
            problems.append(f"{where}: uses layers {', '.join(uses) or 'none'}, but the table "
                            f"says {', '.join(layer.uses) or 'none'}")
        if libraries != layer.libraries:
            problems.append(f"{where}: links {', '.join(sorted(libraries)) or 'no library'}, but "
                            f"the table says {', '.join(sorted(layer.libraries)) or 'none'}")
    for target, (line, _, _) in calls.items():
        if not target.startswith("mrcr_") or target[len("mrcr_"):] not in layers:
            problems.append(f"{rel}:{line}: mrcr_layer({target}) is no layer of {readme}'s "
                            "Layout table")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--root", default=os.path.join(os.path.dirname(__file__), "..", ".."),
                        help="the source tree (default: this script's tree)")
    root = os.path.normpath(parser.parse_args().root)
    readme, cmake = os.path.join(root, "README.md"), os.path.join(root, "CMakeLists.txt")
    problems = []
    try:
        layers = read_layer_table(readme, problems)
        owner = check_table(layers, root, "README.md", problems)
        if problems:  # the includes are judged by a table that is sound, or they are noise
            raise TableProblem()
        check_includes(layers, owner, root, problems)
        check_cmake(layers, cmake, "README.md", problems)
    except TableProblem:
        pass
    except (InputProblem, OSError) as e:
        print(f"check-layers: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"check-layers: {len(problems)} problem(s) against README.md's Layout table",
              file=sys.stderr)
        return 1
    print(f"check-layers: {len(layers)} layers; every include and mrcr_layer line agrees")
    return 0


if __name__ == "__main__":
    sys.exit(main())
