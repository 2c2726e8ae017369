"""What a stage's results depend on beyond its config: the package code it runs.

Snakemake's own code trigger covers only a rule's text, so each rule carries a hash of the
code its stage runs as a param. A stage is named by its command in the CLI (`cli:cmd_model`):
the hash covers that function, the CLI's top-level functions and names it reaches, and every
modexp module those import, followed through their imports. The CLI's parser and the other
stages' commands are not in it, so editing them reruns nothing. The hash is of the code's
syntax tree without docstrings (comments are not in the tree), so editing the prose does not
rerun a study of many hours. The code hashed is the checkout's (`package`), the code the rules
run (the workflow puts the checkout's src/ first on PYTHONPATH).
"""

from __future__ import annotations

import ast
import copy
import functools
import hashlib
from pathlib import Path

PACKAGE = Path(__file__).parent


def _without_docstrings(tree: ast.AST) -> ast.AST:
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                node.body = body[1:] or [ast.Pass()]
    return tree


def _digest(trees) -> str:
    digest = hashlib.sha256()
    for tree in trees:
        digest.update(ast.dump(_without_docstrings(tree)).encode())
    return digest.hexdigest()[:16]


def source_hash(*sources: str) -> str:
    return _digest(ast.parse(source) for source in sources)


def _imports(tree: ast.AST) -> set[str]:
    """The modexp modules a piece of code imports, anywhere in it (`from . import x`, `from .x import y`)."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            names.update([node.module] if node.module else [alias.name for alias in node.names])
    return names


def _top_level(tree: ast.Module) -> dict[str, ast.stmt]:
    """A module's top-level statements by the names they define."""
    named = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            named[node.name] = node
        elif isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                named[(alias.asname or alias.name).split(".")[0]] = node
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for target in targets:
                for name in ast.walk(target):
                    if isinstance(name, ast.Name):
                        named[name.id] = node
    return named


def _reached(tree: ast.Module, entry: str) -> list[ast.stmt]:
    """The top-level statements of a module that its function `entry` reaches by name."""
    named = _top_level(tree)
    if entry not in named:
        raise KeyError(f"no top-level {entry} in the module")
    seen, todo, order = set(), [entry], []
    while todo:
        name = todo.pop()
        node = named.get(name)
        if node is None or id(node) in seen:
            continue
        seen.add(id(node))
        order.append(node)
        todo.extend(n.id for n in ast.walk(node) if isinstance(n, ast.Name))
    return sorted(order, key=lambda node: node.lineno)


@functools.lru_cache(maxsize=None)
def _parsed(path: Path, stamp) -> ast.Module:
    """A module's syntax tree, read once a process per version of the file (`stamp`); not to be changed."""
    return ast.parse(path.read_text())


@functools.lru_cache(maxsize=None)
def _dump(path: Path, stamp, entry: str | None = None) -> str:
    """What the hash takes of a module (or of what its function `entry` reaches), once a process
    per version of the file: the workflow asks for each stage's hash, and most share modules."""
    if entry is None:
        return ast.dump(_without_docstrings(ast.parse(path.read_text())))
    return "".join(ast.dump(_without_docstrings(copy.deepcopy(node))) for node in _reached(_parsed(path, stamp), entry))


@functools.lru_cache(maxsize=None)
def _imported(path: Path, stamp, entry: str | None = None) -> frozenset[str]:
    """The modexp modules a module (or what its function `entry` reaches) imports, once a process per version."""
    tree = _parsed(path, stamp)
    return frozenset().union(*(_imports(node) for node in _reached(tree, entry))) if entry else frozenset(_imports(tree))


def code_hash(*entries: str, package: str | Path = PACKAGE) -> str:
    """The hash of the code a stage runs: `module:function` entries (the function and what it
    reaches in its module) or whole modules by name, and every modexp module they import;
    io (its output writing) is always included."""
    package = Path(package)

    def source(name: str) -> tuple[Path, tuple]:
        path = package / f"{name}.py"
        status = path.stat()
        return path, (status.st_mtime_ns, status.st_size)


    parts, modules = {}, set()
    for entry in entries:
        module, _, function = entry.partition(":")
        if function:
            parts[entry] = _dump(*source(module), function)
            modules |= _imported(*source(module), function)
        else:
            modules.add(module)
    todo = ["io", *modules]
    while todo:
        name = todo.pop()
        if name in parts:
            continue
        parts[name] = _dump(*source(name))
        todo.extend(_imported(*source(name)))
    digest = hashlib.sha256()
    for key in sorted(parts):
        digest.update(parts[key].encode())
    return digest.hexdigest()[:16]
