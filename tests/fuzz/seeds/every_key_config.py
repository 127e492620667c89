#!/usr/bin/env python3
"""Prints a tracker/dock config that sets every key of docs/config.md's key tables to its default, nested as
the loader reads it (the fuzz corpora's "every section" seed). Usage: every_key_config.py docs/config.md"""
import re
import sys


def main(path):
    tree = {}
    in_keys = False
    for line in open(path, encoding="utf-8"):
        if line.startswith("## Keys"):
            in_keys = True
        if line.startswith("#### `preset: papers`") or line.startswith("<!-- end of the generated"):
            in_keys = False
        row = re.match(r"^\| `([^`]+)`(?: \*ext\*)? \| [^|]* \| ([^|]*) \|", line)
        if not in_keys or not row:
            continue
        key, default = row.group(1), row.group(2).strip()
        node = tree
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = default
    out = []

    def emit(node, indent):
        for key, value in node.items():
            if isinstance(value, dict):
                out.append(" " * indent + key + ":")
                emit(value, indent + 2)
            else:
                out.append(" " * indent + f"{key}: {value}")

    emit(tree, 0)
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
