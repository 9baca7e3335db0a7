#!/usr/bin/env python3
"""Every include of another room is declared: a file in library A that includes "core/x/…" or
"render/y/…" must have B (the library of that folder) among A's direct CMake dependencies.

Rooms are the folders that hold a romscope_library(NAME … DEPS …) call; a dependency is named
in DEPS or PRIVATE_DEPS of that call, or in a target_link_libraries(romscope_NAME …)
of the same CMakeLists.txt. romscope::core (core/CMakeLists.txt: every core library) declares
all of core. Exit 1 with one line per undeclared include (file:line: what).

Usage: check_room_includes.py [REPO_ROOT]
"""
import pathlib
import re
import sys

LIBRARY_CALL = re.compile(r"romscope_library\(\s*(\w+)(.*?)\)", re.S)
LINK_CALL = re.compile(r"target_link_libraries\(\s*romscope_(\w+)(.*?)\)", re.S)
ALIAS = re.compile(r"romscope::(\w+)")
INCLUDE = re.compile(r'^\s*#\s*include\s+"((?:core|render|app)/[^"]+)"')
SOURCE_SUFFIXES = {".cpp", ".h", ".hpp", ".inc"}


def strip_comments(cmake_text):
    return "\n".join(line.split("#", 1)[0] for line in cmake_text.splitlines())


def find_rooms(root):
    """{folder (relative, posix): (library name, {declared library names})}"""
    rooms = {}
    for cmake in root.glob("**/CMakeLists.txt"):
        rel = cmake.parent.relative_to(root).as_posix()
        if rel.startswith(("build", "tests", "third_party")):
            continue
        text = strip_comments(cmake.read_text())
        for name, body in LIBRARY_CALL.findall(text):
            deps = set(ALIAS.findall(body))
            for target, link_body in LINK_CALL.findall(text):
                if target == name:
                    deps |= set(ALIAS.findall(link_body))
            rooms[rel] = (name, deps)
    core = {name for folder, (name, _) in rooms.items() if folder.startswith("core/")}
    for folder, (name, deps) in rooms.items():
        if "core" in deps:
            deps |= core
    return rooms


def room_of(path, rooms):
    """The deepest room folder that holds path (a posix path relative to the root)."""
    best = None
    for folder in rooms:
        if path.startswith(folder + "/") and (best is None or len(folder) > len(best)):
            best = folder
    return best


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    rooms = find_rooms(root)
    if not rooms:
        print(f"{root}: no romscope_library() found", file=sys.stderr)
        return 2
    problems = []
    for folder, (name, deps) in sorted(rooms.items()):
        for source in sorted((root / folder).iterdir()):
            if source.suffix not in SOURCE_SUFFIXES:
                continue
            rel = source.relative_to(root).as_posix()
            if room_of(rel, rooms) != folder:
                continue
            for number, line in enumerate(source.read_text().splitlines(), 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                target_room = room_of(match.group(1), rooms)
                if target_room is None or target_room == folder:
                    continue
                target_name = rooms[target_room][0]
                if target_name not in deps:
                    problems.append(f"{rel}:{number}: romscope::{name} includes "
                                    f"{match.group(1)} but does not declare romscope::{target_name}")
    for problem in problems:
        print(problem)
    print(f"{len(rooms)} rooms checked, {len(problems)} undeclared includes")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
