#!/usr/bin/env python3
"""What a shared build of fr9dof would fail to link, found in the static build (ctest
exports_for_shared_build).

The libraries are compiled with hidden visibility in every build (CMakeLists.txt,
fr9dof_hide_symbols), and on GCC/Clang FR9DOF_API and FR9DOF_IO_API mark a symbol default
whatever the build: so the objects of the static archives already carry the visibility the
shared libraries export. A symbol that the I/O library needs from the core, or that a
program (the CLI, the examples, the Python module) needs from either library, and that is
defined there only hidden, is an undefined reference of the shared build (a missing export
macro). Each such symbol is printed with who needs it; the exit status is 1 when there is one.

usage: check-exports.py CORE.a IO.a [OBJECT.o ...]
"""
import collections
import subprocess
import sys


def symbols(path):
    """(bind, visibility, section, name) of every symbol of an object or archive."""
    out = subprocess.run(["readelf", "-sW", path], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        parts = line.split()
        if len(parts) >= 8 and parts[0].endswith(":") and parts[4] in ("GLOBAL", "WEAK"):
            yield parts[4], parts[5], parts[6], parts[7]


def definitions(path):
    """name -> True when some definition in `path` is visible (default)."""
    out = {}
    for _, vis, ndx, name in symbols(path):
        if ndx != "UND":
            out[name] = out.get(name, False) or vis == "DEFAULT"
    return out


def needs(paths):
    """name -> the files that refer to it and define it nowhere among `paths`."""
    defined, wanted = set(), collections.defaultdict(set)
    for p in paths:
        for _, _, ndx, name in symbols(p):
            (wanted[name].add(p) if ndx == "UND" else defined.add(name))
    return {n: w for n, w in wanted.items() if n not in defined}


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    core, io, objects = argv[1], argv[2], argv[3:]
    import os
    absent = [p for p in [core, io] + objects if not os.path.exists(p)]
    if absent:
        print(f"{len(absent)} files not built (build every target first), e.g. {absent[0]}")
        return 1
    core_defs, io_defs = definitions(core), definitions(io)
    missing = []
    for name, who in needs([io]).items():  # libfr9dof_io.so on libfr9dof.so
        if core_defs.get(name) is False and name not in io_defs:
            missing.append((name, "core", {io}))
    for name, who in needs(objects).items():  # the programs on both
        for lib, defs in (("core", core_defs), ("io", io_defs)):
            if defs.get(name) is False:
                missing.append((name, lib, who))
    for name, lib, who in sorted(missing):
        shown = subprocess.run(["c++filt", name], capture_output=True, text=True).stdout.strip()
        users = ", ".join(sorted(w.rsplit("/", 1)[-1] for w in who))
        print(f"hidden in the {lib} library but needed by {users}: {shown}")
    print(f"{len(objects)} objects and the I/O library checked: {len(missing)} symbol(s) "
          f"a shared build would not export")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
