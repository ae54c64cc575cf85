"""docs/architecture.md held to the code: the package's imports, read with ``ast``.

Every ``import`` and ``from ... import`` of every module of ``python/knotwork`` counts,
inside functions too (a lazy import is still a dependency); only imports under
``if TYPE_CHECKING:`` do not (they never run). Importing ``a.b.c`` also runs the
``__init__`` of ``a.b`` (unless the importer lives inside it), so that counts as well.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "python" / "knotwork"

# The rooms of docs/architecture.md. A module's room is its subpackage; the modules at
# the top level are the library's, but for the front door and the two applications.
LIBRARY_INTERNALS = {"knotwork._core", "knotwork._arrays", "knotwork._evaluation"}
FRONT_DOOR = "knotwork"
APPLICATIONS = {"knotwork.cli"}
COURSEWARE = "knotwork.notes"
STUDIO = "knotwork.studio"


@dataclass(frozen=True)
class Import:
    importer: str  # the module that imports
    target: str  # the module it needs (a submodule where the name is one)
    names: tuple[str, ...]  # the names it takes (empty for ``import x``)
    line: int


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {
    _module_name(p): p for p in sorted(PACKAGE.rglob("*.py")) if "__pycache__" not in p.parts
}
MODULES[f"{FRONT_DOOR}._core"] = PACKAGE / "_core.pyi"


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _runtime_nodes(tree: ast.AST) -> list[ast.AST]:
    """Every node, less the bodies of ``if TYPE_CHECKING:`` (their ``else`` runs)."""
    out: list[ast.AST] = []
    stack: list[ast.AST] = [tree]
    while stack:
        node = stack.pop()
        out.append(node)
        if isinstance(node, ast.If) and _is_type_checking(node.test):
            stack.extend(node.orelse)
            continue
        stack.extend(ast.iter_child_nodes(node))
    return out


def _package(name: str, path: Path) -> str:
    return name if path.name == "__init__.py" else name.rpartition(".")[0]


def _from_module(package: str, node: ast.ImportFrom) -> str:
    """The module a ``from ... import`` reads, relative levels resolved."""
    if not node.level:
        return node.module or ""
    base = package.split(".")[: len(package.split(".")) - node.level + 1]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(name: str, path: Path) -> list[Import]:
    package = _package(name, path)
    found = []
    for node in _runtime_nodes(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith(FRONT_DOOR):
                    found.append(Import(name, alias.name, (), node.lineno))
        elif isinstance(node, ast.ImportFrom):
            module = _from_module(package, node)
            if not module.startswith(FRONT_DOOR):
                continue
            for alias in node.names:
                sub = f"{module}.{alias.name}"
                target = sub if sub in MODULES else module
                found.append(Import(name, target, (alias.name,), node.lineno))
    return found


IMPORTS = [imp for name, path in MODULES.items() for imp in _imports(name, path)]


def _needs(imp: Import) -> set[str]:
    """The modules an import runs: the target and the packages above it that are not
    the importer's own (those are already running), and an own package whose names it
    reads (``from .. import __version__`` needs that ``__init__`` to have run)."""
    parts = imp.target.split(".")
    runs = {".".join(parts[:k]) for k in range(1, len(parts) + 1)}
    mine = imp.importer.split(".")
    own = {".".join(mine[:k]) for k in range(1, len(mine))}
    return {m for m in runs - own if m in MODULES} | ({imp.target} & set(MODULES))


def _graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {name: set() for name in MODULES}
    for imp in IMPORTS:
        graph[imp.importer] |= _needs(imp) - {imp.importer}
    return graph


SUBPACKAGES = {m for m, p in MODULES.items() if p.name == "__init__.py" and m != FRONT_DOOR}
LIBRARY_ROOMS = {
    "library",
    "knotwork.curves",
    "knotwork.surfaces",
    "knotwork.interop",
    "knotwork.io",
}
INTEROP = "knotwork.interop"
SURFACES = "knotwork.surfaces"
# The other libraries whose curves knotwork.interop converts, the file-format libraries
# of knotwork.io, matplotlib (knotwork.plot), dask (knotwork.dask), anywidget (the
# studio's notebook widget) and trimesh (surface meshes): optional extras, imported when
# called.
PEERS = {"scipy", "geomdl", "rhino3dm", "OCP"}  # the curves of other libraries
PEERS |= {"ezdxf", "svgelements", "matplotlib", "dask", "anywidget", "trimesh"}  # other extras


def _room(module: str) -> str:
    """A subpackage, the front door, an application, or "library" (the top modules)."""
    if module in APPLICATIONS or module == FRONT_DOOR:
        return module
    top = ".".join(module.split(".")[:2])
    return top if top in SUBPACKAGES else "library"


def _private_names(imp: Import) -> bool:
    """Whether it takes a private name (not merely the private module it imports)."""
    names = [n for n in imp.names if not imp.target.endswith(f".{n}")]
    return any(_is_private_name(n) for n in names)


def _is_private(imp: Import) -> bool:
    return any(p.startswith("_") for p in imp.target.split(".")[1:]) or _private_names(imp)


def test_every_module_is_read() -> None:
    assert {"knotwork.curves.base", "knotwork.notes.tour", "knotwork.studio.api"} <= set(MODULES)
    assert any(imp.target == "knotwork.curves.fitting" for imp in IMPORTS)


def test_no_import_cycle() -> None:
    graph = _graph()
    state: dict[str, int] = {}  # 1: on the path, 2: done

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycle = [*path[path.index(nxt) :], nxt]
                pytest.fail("import cycle: " + " -> ".join(cycle))
            if nxt not in state:
                visit(nxt, [*path, nxt])
        state[node] = 2

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])


def test_the_library_imports_neither_the_courseware_nor_the_applications() -> None:
    bad = [
        imp
        for imp in IMPORTS
        if _room(imp.importer) in LIBRARY_ROOMS
        and any(
            m == COURSEWARE or m.startswith((f"{COURSEWARE}.", STUDIO)) or m in APPLICATIONS
            for m in _needs(imp)
        )
    ]
    assert bad == []


def test_the_front_door_takes_only_check_from_the_courseware_and_nothing_from_the_apps() -> None:
    front = [imp for imp in IMPORTS if imp.importer == FRONT_DOOR]
    courseware = {(imp.target, imp.names) for imp in front if imp.target.startswith(COURSEWARE)}
    assert courseware == {("knotwork.notes.check", ("check",))}
    assert not [imp for imp in front if imp.target.startswith(STUDIO) or imp.target in APPLICATIONS]


def test_no_private_name_crosses_a_room() -> None:
    """A room's private modules and names are its own; the library's internals
    (``_core``, ``_arrays``, ``_evaluation``) serve the library rooms only."""
    bad = []
    for imp in IMPORTS:
        if not _is_private(imp) or _room(imp.importer) == _room(imp.target):
            continue
        library = _room(imp.importer) in LIBRARY_ROOMS | {FRONT_DOOR}
        if library and imp.target in LIBRARY_INTERNALS and not _private_names(imp):
            continue
        bad.append(f"{imp.importer}:{imp.line} imports {imp.names or ''} from {imp.target}")
    assert bad == []


def _bound_modules(name: str, path: Path, tree: ast.AST) -> dict[str, str]:
    """The local names its imports bind to knotwork modules (``symbolic`` for
    ``from . import symbolic``, ``knotwork`` for ``import knotwork.notes``)."""
    package = _package(name, path)
    bound: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.startswith(FRONT_DOOR):
                    local = alias.asname or alias.name.split(".")[0]
                    bound[local] = alias.name if alias.asname else FRONT_DOOR
        elif isinstance(node, ast.ImportFrom):
            module = _from_module(package, node)
            for alias in node.names:
                if f"{module}.{alias.name}" in MODULES:
                    bound[alias.asname or alias.name] = f"{module}.{alias.name}"
    return bound


def _dotted(node: ast.expr) -> list[str] | None:
    """``a.b.c`` as ``["a", "b", "c"]``; None for anything but names and attributes."""
    if isinstance(node, ast.Name):
        return [node.id]
    if isinstance(node, ast.Attribute):
        head = _dotted(node.value)
        return None if head is None else [*head, node.attr]
    return None


def _private_attributes(name: str, path: Path) -> list[str]:
    """Private names it reads off another knotwork module (``symbolic._triangle``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    bound = _bound_modules(name, path, tree)
    found = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Attribute) or not _is_private_name(node.attr):
            continue
        chain = _dotted(node.value)
        if chain is None or chain[0] not in bound:
            continue
        owner = ".".join([bound[chain[0]], *chain[1:]])
        if owner in MODULES and owner != name and f"{owner}.{node.attr}" not in MODULES:
            found.append(f"{name}:{node.lineno} reads {owner}.{node.attr}")
    return found


def _is_private_name(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def test_no_module_takes_a_private_name_of_another() -> None:
    """Stricter than the rooms: inside a room too (the courseware's explain and tour
    once took ``_Renderer``, ``_render_poly`` and more from symbolic), no module imports
    a private name of another or reads one off an imported module. A private module
    (``_core``, ``_arrays``, ``curves._toolbox``) is the rule above's; its public names
    are its room's to share."""
    bad = [
        f"{imp.importer}:{imp.line} imports {imp.names} from {imp.target}"
        for imp in IMPORTS
        if _private_names(imp) and imp.importer != imp.target
    ]
    bad += [hit for name, path in MODULES.items() for hit in _private_attributes(name, path)]
    assert bad == []


def test_the_map_names_every_room() -> None:
    text = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    rooms = {m.split(".")[1] for m in MODULES if m != FRONT_DOOR}
    missing = [room for room in sorted(rooms) if f"`{room}" not in text]
    assert missing == []


def test_interop_never_imports_the_curves() -> None:
    """The curve classes call into interop/, so interop/ imports none of curves/ (which
    would be a cycle): it returns parts and reads curves through their properties."""
    bad = [
        f"{imp.importer}:{imp.line} imports {imp.target}"
        for imp in IMPORTS
        if imp.importer.startswith(INTEROP)
        and any(m.startswith("knotwork.curves") for m in _needs(imp))
    ]
    assert bad == []


def test_the_curves_and_their_converters_never_import_the_surfaces() -> None:
    """Surfaces are built on the curves (rows of a net, isocurves, constructions from
    curves), so curves/, interop/ and io/ import nothing of surfaces/, lazily neither."""
    bad = [
        f"{imp.importer}:{imp.line} imports {imp.target}"
        for imp in IMPORTS
        if _room(imp.importer) in {"knotwork.curves", INTEROP, "knotwork.io"}
        and any(m.startswith(SURFACES) for m in _needs(imp))
    ]
    assert bad == []


def _peer_imports(path: Path) -> list[tuple[int, str, bool]]:
    """``(line, peer, at_top_level)`` of each import of a peer library."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    top = {id(node) for node in tree.body}
    found = []
    for node in _runtime_nodes(tree):
        names: list[str] = []
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            names = [node.module]
        for name in names:
            if name.split(".")[0] in PEERS:
                found.append((node.lineno, name.split(".")[0], id(node) in top))
    return found


def test_peers_are_imported_only_when_called_and_never_by_the_curves() -> None:
    bad = []
    for name, path in MODULES.items():
        for line, peer, top in _peer_imports(path):
            if top or name.startswith("knotwork.curves"):
                bad.append(f"{name}:{line} imports {peer}")
    assert bad == []
    assert (PACKAGE / "interop" / "rhino.py").is_file()


def _studio_trees() -> list[tuple[str, str, ast.AST]]:
    return [
        (name, path.read_text(encoding="utf-8"), ast.parse(path.read_text(encoding="utf-8")))
        for name, path in MODULES.items()
        if name == STUDIO or name.startswith(f"{STUDIO}.")
    ]


def _mentions(node: ast.AST, word: str) -> bool:
    return any(
        (isinstance(n, ast.Name) and word in n.id.lower())
        or (isinstance(n, ast.Attribute) and word in n.attr.lower())
        for n in ast.walk(node)
    )


def test_the_studio_leaves_the_mathematics_to_the_library() -> None:
    """The studio shapes requests and calls the public API: the rational curve's de Boor
    net and basis come from ``NURBS`` itself. So no studio module reads a curve's
    ``homogeneous`` form, projects (divides by a column of an array, ``h[:, 2:3]``, or
    calls ``np.divide``), or multiplies anything by weights (the rational basis
    ``w_i N_i / sum w_j N_j``). It imports no private name (the rules above)."""
    bad = []
    for name, source, tree in _studio_trees():
        for node in ast.walk(tree):
            where = f"{name}:{getattr(node, 'lineno', '?')}"
            if isinstance(node, ast.Attribute) and node.attr == "homogeneous":
                bad.append(f"{where} reads .homogeneous")
            elif isinstance(node, ast.Attribute) and node.attr == "divide":
                bad.append(f"{where} calls divide")
            elif isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div):
                if isinstance(node.right, ast.Subscript):
                    bad.append(f"{where} divides by {ast.get_source_segment(source, node.right)}")
            elif isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mult):
                if _mentions(node.left, "weight") or _mentions(node.right, "weight"):
                    bad.append(f"{where} weighs: {ast.get_source_segment(source, node)}")
    assert bad == []
    assert not [imp for imp in IMPORTS if imp.importer.startswith(STUDIO) and _is_private(imp)], (
        "the studio imports a private name"
    )
