"""Overrides of a case folder's parameters.txt (docs/formats.md): `key = value` lines, each key
once. Only keys the file already has may be set, so a typo is an error, not a silent no-op."""
import os


def override(path, values):
    with open(path) as parameters:
        lines = parameters.read().splitlines()
    remaining = {key: value for key, value in values.items()}
    for number, line in enumerate(lines):
        key = line.split("=", 1)[0].strip() if "=" in line and not line.lstrip().startswith("#") else None
        if key in remaining:
            lines[number] = f"{key} = {remaining.pop(key)}"
    if remaining:
        raise KeyError(f"{path} has no parameter {', '.join(sorted(remaining))}: check the spelling "
                       f"against docs/formats.md (parameters.txt)")
    temporary = path + ".tmp"
    with open(temporary, "w") as out:
        out.write("\n".join(lines) + "\n")
    os.replace(temporary, path)
