"""The house rules, checked on the source: no import circles between the package's modules
(counting imports inside functions too), no module importing another module's private
names, and no citation of files that do not ship with the repository."""

import ast
import re

from conftest import ROOT

PKG = ROOT / "raytrace"


def _module_name(path):
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _imports():
    """module -> set of (imported module, names) for every import in raytrace/."""
    mods = {_module_name(p): p for p in PKG.rglob("*.py")}
    graph = {}
    for name, path in mods.items():
        is_pkg = path.name == "__init__.py"
        base = name.split(".") if is_pkg else name.split(".")[:-1]
        out = []
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    anchor = base[: len(base) - node.level + 1]
                    target = ".".join(anchor + ([node.module] if node.module else []))
                else:
                    target = node.module or ""
                for a in node.names:
                    sub = f"{target}.{a.name}"
                    out.append((sub if sub in mods else target, a.name))
            elif isinstance(node, ast.Import):
                out.extend((a.name, None) for a in node.names)
        graph[name] = [(t, n) for t, n in out if t in mods and t != name]
    return graph


def test01_no_import_circles():
    graph = {m: {t for t, _ in deps} for m, deps in _imports().items()}
    # a package's __init__ importing its own submodules is how packages expose them
    for m in graph:
        graph[m] = {t for t in graph[m] if not t.startswith(m + ".")}
    state, stack, cycles = {}, [], []

    def visit(m):
        state[m] = 1
        stack.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                cycles.append(stack[stack.index(t) :] + [t])
            elif t not in state:
                visit(t)
        stack.pop()
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m)
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)


def test02_no_private_names_across_modules():
    bad = [
        f"{m} imports {n} from {t}"
        for m, deps in _imports().items()
        for t, n in deps
        if n and n.startswith("_") and not n.startswith("__")
    ]
    assert not bad, bad


def test03_the_repository_stands_alone():
    pattern = re.compile(r"\.\./shared|shared/seed|ERRATA|FIELD-NOTES|000_b2c7cbdf")
    hits = [
        f"{p.relative_to(ROOT)}:{i}"
        for d in ("raytrace", "tests", "benchmarks", "docs")
        for p in (ROOT / d).rglob("*")
        if p.suffix in (".py", ".md", ".toml") and p.name != "test_architecture.py"
        for i, line in enumerate(p.read_text().splitlines(), 1)
        if pattern.search(line)
    ]
    hits += [
        f"README.md:{i}"
        for i, line in enumerate((ROOT / "README.md").read_text().splitlines(), 1)
        if pattern.search(line)
    ]
    assert not hits, hits
