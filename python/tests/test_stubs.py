"""The type stubs (hatp/__init__.pyi) describe exactly the public API, and every public class,
function, method and property has a docstring."""

import ast
import pathlib

import hatp

STUBS = pathlib.Path(hatp.__file__).with_name("__init__.pyi")


def stub_tree():
    return ast.parse(STUBS.read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_stubs_are_installed_with_the_package():
    assert STUBS.exists()
    assert STUBS.with_name("py.typed").exists()


def test_stubs_name_every_public_class_and_function_and_nothing_else():
    tree = stub_tree()
    stubbed = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    assert stubbed == set(hatp.__all__)


def test_stubs_name_every_member_of_every_class():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef):
            continue
        cls = getattr(hatp, node.name)
        # (annotated names, such as CheckError.diagnostics, are instance attributes)
        stubbed = public(item.name for item in node.body if isinstance(item, ast.FunctionDef))
        runtime = public(name for name in dir(cls) if name not in dir(Exception) or not issubclass(cls, Exception))
        assert stubbed == runtime, node.name


def test_every_public_class_function_and_member_has_a_docstring():
    missing = []
    for name in hatp.__all__:
        obj = getattr(hatp, name)
        if not (obj.__doc__ or "").strip():
            missing.append(name)
        if isinstance(obj, type) and not issubclass(obj, Exception):
            for member, value in vars(obj).items():
                if not member.startswith("_") and not (getattr(value, "__doc__", None) or "").strip():
                    missing.append(f"{name}.{member}")
    assert missing == []
