#!/usr/bin/env python3
"""The README's layers, checked on the includes (issue 33).

Every C++ file in a layer may include only the layers the table below allows: the engine and the
model know nothing of storage or HTTP, the executors and the CLI never include the HTTP layer
(api/), and api/ reaches storage/ only through service/. No source file is over 400 lines
counting its header with it. Usage: layering_test.py SOURCE_DIR. Exit 1 with every offence named.
"""
import pathlib
import re
import subprocess
import sys

# Layer (a folder, or a subfolder where it differs from its parent) -> the layers it may include.
BASE = {"quantities", "names"}  # units and ranges; enum names: below everything
ALLOWED = {
    "quantities": set(),
    "names": set(),
    "text": set(),  # CSV tables, UTF-8
    "engine": BASE,
    "model": BASE | {"text"},
    "spec": BASE | {"engine", "repose"},  # repose/version.hpp: the engine version stamp
    "storage": BASE | {"engine", "spec"},
    "service": BASE | {"engine", "model", "spec", "storage", "text"},
    # The HTTP adapter: storage only through service/.
    "api": BASE | {"service", "engine", "model", "spec", "text", "repose"},
    # The executors and the CLI: never the HTTP layer.
    "server/executor": BASE | {"server/executor", "service", "storage", "engine", "model",
                               "spec", "text"},
    # `repose serve` starts the daemon (server/), which is the one place that wires api/ in.
    "server/cli": BASE | {"server/cli", "server", "server/executor", "service", "storage",
                          "engine", "model", "spec", "text", "repose"},
    "server": BASE | {"server", "server/executor", "server/cli", "api", "service", "storage",
                      "engine", "model", "spec", "text", "repose"},
}
MAX_LINES = 400
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def layer_of(path):
    parts = path.split("/")
    two = "/".join(parts[:2])
    if two in ALLOWED:
        return two
    return parts[0] if parts[0] in ALLOWED else None


def target_layer(include):
    parts = include.split("/")
    if len(parts) < 2:
        return None  # a generated header next to the file
    two = "/".join(parts[:2])
    return two if two in ALLOWED and len(parts) > 2 else parts[0]


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    listed = subprocess.run(["git", "-C", str(root), "ls-files", "*.cpp", "*.hpp"],
                            capture_output=True, text=True)
    if listed.returncode == 0:
        files = listed.stdout.split()
    else:  # not a git checkout (an exported tree): every source outside the build folders
        files = sorted(str(p.relative_to(root)) for ext in ("*.cpp", "*.hpp")
                       for p in root.rglob(ext) if "build" not in p.relative_to(root).parts[:1])
    offences = []
    for rel in files:
        layer = layer_of(rel)
        text = (root / rel).read_text(errors="replace")
        if layer is not None:
            for inc in INCLUDE.findall(text):
                target = target_layer(inc)
                if target is None or target == layer:
                    continue
                if target not in ALLOWED[layer] and target != "repose":
                    offences.append(f"{rel}: includes {inc} ({layer} may not use {target})")
                elif target == "repose" and "repose" not in ALLOWED[layer]:
                    offences.append(f"{rel}: includes {inc} ({layer} may not use the build's "
                                    "generated headers)")
        if rel.endswith(".cpp"):
            header = root / (rel[:-4] + ".hpp")
            lines = text.count("\n") + (header.read_text().count("\n") if header.exists() else 0)
            if lines > MAX_LINES:
                offences.append(f"{rel}: {lines} lines with its header (at most {MAX_LINES})")
    for o in offences:
        print(o)
    print(f"layering: {len(files)} files, {len(offences)} offences")
    return 1 if offences else 0


if __name__ == "__main__":
    sys.exit(main())
