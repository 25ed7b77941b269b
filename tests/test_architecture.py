"""The package's layering (docs/architecture.md), checked on the source: every module has a layer,
no import (at the top of a module or inside a function) goes from a lower layer into a higher
one except through a documented seam, the imports form no cycle (function-level imports
counted), the physics core imports no upper layer, and no module imports a private name of
another (``from .x import _y`` or ``x._y`` of a sidecrash module ``x``).

The checks parse every module of the package with :mod:`ast`; nothing is imported.
"""
from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

import sidecrash

PACKAGE_DIR = Path(sidecrash.__file__).resolve().parent
PACKAGE = "sidecrash"

#: The physics core: one collision's equations, no runs, no files (docs/architecture.md).
PHYSICS_CORE = ("vehicle", "contact", "collision", "tyre", "occupant", "energy", "injury")

#: What the physics core must not import: the runs, the crash tests, the study, the analysis,
#: reporting and plotting, the command line (and the flat modules these layers are made of).
ABOVE_THE_CORE = ("simulation", "kernel", "batch", "crashtest", "study", "analysis", "plotting", "reporting",
                  "animation", "commands", "cli", "nhtsa", "experiment", "isomme", "fetch", "riskfit", "reconstruct",
                  "sidetests", "uncertainty", "calibration", "studyconfig", "provenance")


@dataclass(frozen=True)
class Import:
    """One import of a sidecrash module by another."""

    importer: str
    target: str
    names: tuple[str, ...]
    line: int
    top_level: bool


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE_DIR.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE_DIR.rglob("*.py"))}


def _is_package(name: str) -> bool:
    return MODULES.get(name, Path()).name == "__init__.py"


def _resolve(importer: str, module: str | None, level: int) -> str:
    """Absolute name of the module of ``from <level dots><module> import ...`` in ``importer``."""
    if level == 0:
        return module or ""
    base = importer.split(".") if _is_package(importer) else importer.split(".")[:-1]
    base = base[: len(base) - (level - 1)]
    return ".".join(base + ([module] if module else []))


def _top_level_nodes(tree: ast.Module) -> set[int]:
    """ids of the import statements run when the module is imported (not in functions or
    ``if TYPE_CHECKING`` blocks)."""
    found: set[int] = set()

    def walk(body):
        for node in body:
            if isinstance(node, (ast.Import, ast.ImportFrom)):
                found.add(id(node))
            elif isinstance(node, ast.If) and "TYPE_CHECKING" not in ast.unparse(node.test):
                walk(node.body)
                walk(node.orelse)
            elif isinstance(node, ast.Try):
                walk(node.body)
                for handler in node.handlers:
                    walk(handler.body)
                walk(node.orelse)
                walk(node.finalbody)

    walk(tree.body)
    return found


def _imports(name: str) -> tuple[list[Import], dict[str, str]]:
    """The sidecrash imports of a module and its local names bound to sidecrash modules."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    top = _top_level_nodes(tree)
    found, bound = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name == PACKAGE or alias.name.startswith(PACKAGE + "."):
                    found.append(Import(name, alias.name, (), node.lineno, id(node) in top))
                    if alias.asname:
                        bound[alias.asname] = alias.name
                    elif alias.name == PACKAGE:
                        bound[PACKAGE] = PACKAGE
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(name, node.module, node.level)
            if not (target == PACKAGE or target.startswith(PACKAGE + ".")):
                continue
            names = tuple(alias.name for alias in node.names)
            found.append(Import(name, target, names, node.lineno, id(node) in top))
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                if sub in MODULES:  # ``from . import x``: x is a module
                    bound[alias.asname or alias.name] = sub
    return found, bound


IMPORTS = {name: _imports(name) for name in MODULES}


def _private(attr: str) -> bool:
    return attr.startswith("_") and not (attr.startswith("__") and attr.endswith("__"))


def _layer_of(target: str) -> str:
    return target.split(".")[1] if target.count(".") >= 1 else ""


@pytest.mark.parametrize("core", PHYSICS_CORE)
def test_physics_core_imports_no_upper_layer(core):
    name = f"{PACKAGE}.{core}"
    if name not in MODULES:
        pytest.skip(f"{name} does not exist")
    upward = []
    for imp in IMPORTS[name][0]:
        layers = {_layer_of(imp.target)} | {n for n in imp.names if imp.target == PACKAGE}
        if layers & set(ABOVE_THE_CORE) or imp.target == PACKAGE and not imp.names:
            upward.append(f"line {imp.line}: {imp.target} {imp.names or ''}".rstrip())
    assert not upward, f"{name} imports above the physics core: {upward}"


#: The runs: one collision from a scenario, compiled or not, and many of them.
RUNS = ("simulation", "kernel", "batch")

#: What the runs must not import when they are imported (``SimulationResult.plot`` imports the
#: quick look when called, a convenience above them; docs/architecture.md).
ABOVE_THE_RUNS = tuple(layer for layer in ABOVE_THE_CORE if layer not in RUNS)


@pytest.mark.parametrize("runs", RUNS)
def test_runs_import_no_upper_layer_at_import_time(runs):
    name = f"{PACKAGE}.{runs}"
    upward = [f"line {imp.line}: {imp.target} {imp.names or ''}".rstrip() for imp in IMPORTS[name][0]
              if imp.top_level and ({_layer_of(imp.target)} | ({*imp.names} if imp.target == PACKAGE else set()))
              & set(ABOVE_THE_RUNS)]
    assert not upward, f"{name} imports above the runs: {upward}"


def _targets(imp: Import) -> set[str]:
    """The sidecrash modules an import names: the module, or the submodules of ``from p import m``."""
    subs = {f"{imp.target}.{n}" for n in imp.names if f"{imp.target}.{n}" in MODULES}
    if subs and _is_package(imp.target):
        return subs
    return {imp.target} | subs


def _graph(function_level: bool = False, without: frozenset[tuple[str, str]] = frozenset()) -> dict[str, set[str]]:
    """Module -> modules its imports run (a submodule runs its packages' __init__ first): the
    top-level imports, or with ``function_level`` the imports inside functions too; the edges
    ``without`` left out. A module's own packages are left out: Python has begun importing them
    before the module, so an edge back to them is the package's facade, not a cycle."""
    graph: dict[str, set[str]] = {name: set() for name in MODULES}
    for name, (imports, _) in IMPORTS.items():
        for imp in imports:
            if not (imp.top_level or function_level):
                continue
            for target in _targets(imp):
                if (name, target) in without:
                    continue
                parts = target.split(".")
                for k in range(2, len(parts) + 1):  # the packages on the way, then the module
                    sub = ".".join(parts[:k])
                    if sub in MODULES and sub != name and not name.startswith(sub + "."):
                        graph[name].add(sub)
    return graph


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_top_level_imports_form_no_cycle():
    cycles = _cycles(_graph())
    assert not cycles, f"import cycles (top-level imports): {cycles}"


#: The layers of docs/architecture.md, bottom to top: (name, the modules in it as names below
#: ``sidecrash.``; a package stands for its modules, the longest name that fits wins). A module
#: imports only from its own layer or the ones below, at the top or inside a function.
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("data & checking", ("units", "columns", "errors", "yamlio", "schema", "studyconfig", "params", "scenario",
                         "limits", "signals", "atomic", "paths", "progress", "filecheck", "classes")),
    ("physics core", ("vehicle", "contact", "collision", "tyre", "occupant", "energy", "injury", "injurycurves",
                      "barrier", "loadpaths", "pillars", "seriestable", "hic")),
    ("runs", ("simulation", "kernel", "batch", "regions", "")),  # regions: criteria of a run's result  # "": the package's facade (simulate, simulate_many)
    ("crash tests", ("crashtest",)),
    ("study", ("study",)),
    ("analysis", ("analysis", "literature")),
    ("model studies", ("calibration", "variants", "tradeoff", "sidetests", "uncertainty")),
    # The preflight lives with the study but checks every section of the config, so it calls
    # the checks of every layer below (the analysis, the crash tests, the model studies);
    # study.inputs (the input files of the workflow's rules, named from every section) and
    # study.budget (the derived sizes of every section: grid, uncertainty design) likewise.
    ("study preflight", ("study.preflight", "study.inputs", "study.budget")),
    ("reporting & plotting", ("reporting", "provenance", "plotting", "animation")),
    ("command line", ("cli", "commands")),
)

#: The documented seams: upward imports on purpose, each inside a function (docs/architecture.md);
#: a seam is stale when no import uses any of its entries. (The quick look's seam, simulation ->
#: plotting.animation, is gone: ``sidecrash.plotting.animation.quick_look(result)`` replaced
#: ``SimulationResult.plot()``.)
SEAMS: dict[tuple[str, str], str] = {
    (f"{PACKAGE}.injury", f"{PACKAGE}.regions"):
        "injury checks a risk-curve mapping's region names against the body-region registry, whose "
        "criteria are computed from a run's result (HIC with sidecrash.hic, below both: no cycle)",
    (f"{PACKAGE}.limits", f"{PACKAGE}.injury"):
        "limits.check_model reads a scenario's risk-curve file the way the occupant's injury step will",
}

#: Upward imports into sidecrash.plotting allowed while figures still lived outside plotting/:
#: none since the figures moved to plotting/ (issue 23). Kept empty, so that the checks below
#: keep their form; an entry added here must name the move that removes it.
PLOTTING_MOVE_ALLOWLIST: frozenset[tuple[str, str]] = frozenset()


def _layer(module: str) -> int | None:
    """Index in :data:`LAYERS` of a sidecrash module (None: in no layer)."""
    rest = module[len(PACKAGE) + 1:] if module != PACKAGE else ""
    best: tuple[int, int] | None = None
    for k, (_, names) in enumerate(LAYERS):
        for prefix in names:
            if rest == prefix or (prefix and rest.startswith(prefix + ".")):
                if best is None or len(prefix) > best[1]:
                    best = (k, len(prefix))
    return None if best is None else best[0]


def test_every_module_has_a_layer():
    missing = sorted(name for name in MODULES if _layer(name) is None)
    assert not missing, f"modules in no layer of LAYERS (docs/architecture.md): {missing}"


def _upward() -> list[tuple[str, str, str]]:
    """(importer, target, where) of every import into a higher layer, at the top or in a function."""
    found = []
    for name, (imports, _) in IMPORTS.items():
        for imp in imports:
            for target in _targets(imp):
                if target in MODULES and _layer(target) > _layer(name):
                    where = "top level" if imp.top_level else "in a function"
                    found.append((name, target, f"{name}:{imp.line} ({where}) -> {target} "
                                                f"[{LAYERS[_layer(name)][0]} -> {LAYERS[_layer(target)][0]}]"))
    return found


def test_no_import_goes_into_a_higher_layer_except_through_a_seam():
    allowed = set(SEAMS) | PLOTTING_MOVE_ALLOWLIST
    offenders = sorted(where for name, target, where in _upward() if (name, target) not in allowed)
    assert not offenders, "imports into a higher layer (not a documented seam):\n" + "\n".join(offenders)


def test_the_seams_and_the_allowlist_are_still_used():
    # A seam or allowlist entry that no import needs any more is taken out (it would allow one later).
    used = {(name, target) for name, target, _ in _upward()}
    stale = sorted(reason for reason in set(SEAMS.values()) if not any(SEAMS[e] == reason for e in used if e in SEAMS))
    stale += sorted(map(str, PLOTTING_MOVE_ALLOWLIST - used))
    assert not stale, f"seams or allowlist entries that no upward import uses: {stale}"


#: Seams that close a cycle with every edge counted, each with the split that removes it. Only
#: these are left out of the cycle check below; every other seam must not close one.
CYCLE_SEAMS: dict[tuple[str, str], str] = {}  # none: HIC moved to sidecrash.hic, below injury and regions


def test_imports_form_no_cycle_with_function_level_imports_counted():
    graph = _graph(function_level=True, without=frozenset(CYCLE_SEAMS) | PLOTTING_MOVE_ALLOWLIST)
    cycles = _cycles(graph)
    assert not cycles, f"import cycles (function-level imports counted): {cycles}"


def test_only_the_listed_seams_close_a_cycle():
    # Every edge counted, seams included: the cycles found are exactly those CYCLE_SEAMS names
    # (a seam that closes a new cycle fails here; a fixed one must leave CYCLE_SEAMS).
    assert set(CYCLE_SEAMS) <= set(SEAMS)
    cycles = _cycles(_graph(function_level=True))
    closing = {edge for edge in CYCLE_SEAMS if any(set(edge) <= set(cycle) for cycle in cycles)}
    assert closing == set(CYCLE_SEAMS), f"CYCLE_SEAMS that close no cycle any more: {set(CYCLE_SEAMS) - closing}"
    assert all(any(set(edge) <= set(cycle) for edge in CYCLE_SEAMS) for cycle in cycles), \
        f"import cycles (every edge counted) that no listed seam closes: {cycles}"


def _private_uses(name: str) -> list[str]:
    imports, bound = IMPORTS[name]
    found = [f"{name}:{imp.line} from {imp.target} import {n}" for imp in imports for n in imp.names if _private(n)]
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            base = node.value
            dotted = []
            while isinstance(base, ast.Attribute):
                dotted.insert(0, base.attr)
                base = base.value
            if isinstance(base, ast.Name) and base.id in bound:
                target = ".".join([bound[base.id], *dotted])
                if target in MODULES and target != name:
                    found.append(f"{name}:{node.lineno} {ast.unparse(node)}")
    return found


def test_no_module_uses_a_private_name_of_another():
    offenders = sorted({use for name in MODULES for use in _private_uses(name)})
    assert not offenders, "private names used across modules:\n" + "\n".join(offenders)


def _imports_matplotlib(name: str) -> list[int]:
    """Lines of ``name`` that import matplotlib (anywhere in the module, functions included)."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    lines = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import) and any(a.name.split(".")[0] == "matplotlib" for a in node.names):
            lines.append(node.lineno)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and (node.module or "").split(".")[0] == "matplotlib":
            lines.append(node.lineno)
    return lines


def test_every_figure_lives_in_plotting():
    """No module outside ``sidecrash.plotting`` imports matplotlib or the plotting style, at import
    time or in a function (docs/architecture.md: reporting & plotting)."""
    style = f"{PACKAGE}.plotting.style"
    offenders = []
    for name in MODULES:
        if name == f"{PACKAGE}.plotting" or name.startswith(f"{PACKAGE}.plotting."):
            continue
        offenders += [f"{name}:{line} imports matplotlib" for line in _imports_matplotlib(name)]
        offenders += [f"{name}:{imp.line} imports {imp.target} {imp.names or ''}".rstrip() for imp in IMPORTS[name][0]
                      if imp.target == style or (imp.target == f"{PACKAGE}.plotting" and "style" in imp.names)]
    assert not offenders, "figure code outside sidecrash/plotting/:\n" + "\n".join(offenders)
    assert _imports_matplotlib(f"{PACKAGE}.plotting.style"), "the check must see the style's matplotlib import"


def test_the_checks_see_the_package():
    # The parser finds the modules and their imports (a guard against a check that sees nothing).
    assert f"{PACKAGE}.collision" in MODULES and f"{PACKAGE}.energy" in MODULES
    targets = {imp.target for imp in IMPORTS[f"{PACKAGE}.energy"][0]}
    assert f"{PACKAGE}.collision" in targets
    assert _resolve(f"{PACKAGE}.plotting.example", None, 2) == PACKAGE
    assert _resolve(f"{PACKAGE}.plotting", "style", 1) == f"{PACKAGE}.plotting.style"
