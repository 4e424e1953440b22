"""Every public class, function, method and property of the package says what it does:
a docstring on each (help() and IDEs show them)."""

import inspect

import testbed
from testbed import envs, multiagent, runs, spaces, vector


def public_objects():
    for module in (testbed, envs, multiagent, runs, spaces, vector):
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if inspect.isfunction(obj):
                yield f"{module.__name__}.{name}", obj
            elif inspect.isclass(obj):
                yield f"{module.__name__}.{name}", obj
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    if isinstance(member, (staticmethod, classmethod)):
                        member = member.__func__
                    if inspect.isfunction(member) or isinstance(member, property):
                        yield f"{module.__name__}.{name}.{attr}", member


def test_every_public_name_has_a_docstring():
    names = dict(public_objects())
    assert len(names) > 40  # the walk found the package
    missing = [n for n, obj in names.items() if not (obj.__doc__ or "").strip()]
    assert missing == []
