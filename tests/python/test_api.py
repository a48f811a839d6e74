"""The API is documented and its type stubs match it."""
import ast
import os

import grasp
import grasp.batch

CLASSES = [grasp.Polygon, grasp.Evaluation, grasp.OptimizeResult, grasp.MfComplex, grasp.CertifyResult,
           grasp.FrictionEvaluation, grasp.FrictionOptimum]


def test_issue9_every_public_name_has_a_docstring():
    assert grasp.__doc__ and grasp.batch.__doc__
    for f in (grasp.certify, grasp.generate, grasp.batch.run, grasp.batch.experiment,
              grasp.batch.without_timings, grasp.batch.optimize_file):
        assert f.__doc__, f
    for exc in (grasp.InputError, grasp.CertificateError):
        assert exc.__doc__ and issubclass(exc, ValueError)
    assert issubclass(grasp.CertificateError, grasp.InputError)
    for cls in CLASSES:
        assert cls.__doc__, cls
        for name in dir(cls):
            if name.startswith("_") or name in CLASSES[4].__slots__:
                continue
            assert getattr(cls, name).__doc__, f"{cls.__name__}.{name}"


def test_issue9_stubs_name_what_exists():
    path = os.path.join(os.path.dirname(grasp.__file__), "__init__.pyi")
    tree = ast.parse(open(path).read())
    classes = {c.__name__: c for c in CLASSES + [grasp.InputError, grasp.CertificateError]}
    seen = 0
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            runtime = classes[node.name]
            for item in node.body:
                name = getattr(item, "name", None) or getattr(getattr(item, "target", None), "id", None)
                if name and not name.startswith("__"):
                    assert hasattr(runtime, name) or name in getattr(runtime, "__slots__", ()) or \
                        name in ("code", "indices", "result"), f"{node.name}.{name}"
                    seen += 1
        elif isinstance(node, ast.FunctionDef):
            assert callable(getattr(grasp, node.name)), node.name
    assert seen > 60
    for name in ("Polygon", "certify", "generate", "batch"):
        assert name in grasp.__all__
    assert os.path.exists(os.path.join(os.path.dirname(grasp.__file__), "py.typed"))
