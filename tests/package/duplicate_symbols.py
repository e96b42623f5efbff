#!/usr/bin/python3
"""Fails if a strong (non-weak, non-inline) symbol is defined in more than one object file of the
given static libraries: `nm -C --defined-only` per object; weak (W, V), unique (u), inline and
template instantiations (emitted weak) and local symbols (lower-case types) are skipped.

Usage: duplicate_symbols.py LIB.a [LIB.a ...]
"""
import collections
import subprocess
import sys


def strong_definitions(library):
    """(object, symbol) for every global strong definition in `library`."""
    out = subprocess.run(["nm", "-C", "--defined-only", "--print-file-name", library],
                         check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        # "lib.a:object.o:0000000000000000 T symbol"
        head, _, rest = line.partition(" ")
        kind, _, symbol = rest.partition(" ")
        if kind not in ("T", "D", "B", "R", "G", "S"):
            continue
        obj = head.rsplit(":", 2)[1] if head.count(":") >= 2 else head
        yield obj, symbol


def main():
    if len(sys.argv) < 2:
        print("usage: duplicate_symbols.py LIB.a [LIB.a ...]", file=sys.stderr)
        return 2
    # Objects per demangled name (a set: a constructor's complete- and base-object versions share
    # one demangled name inside one object file).
    where = collections.defaultdict(set)
    for library in sys.argv[1:]:
        for obj, symbol in strong_definitions(library):
            where[symbol].add(f"{library.rsplit('/', 1)[-1]}:{obj}")
    if len(where) < 100:
        print(f"only {len(where)} symbols found: not the libraries expected", file=sys.stderr)
        return 1
    twice = {s: objs for s, objs in where.items() if len(objs) > 1}
    for symbol, objs in sorted(twice.items()):
        print(f"defined {len(objs)} times: {symbol}\n    in " + ", ".join(sorted(objs)))
    print(f"{len(where)} strong symbols in {len(sys.argv) - 1} libraries, {len(twice)} defined twice")
    return 1 if twice else 0


if __name__ == "__main__":
    sys.exit(main())
