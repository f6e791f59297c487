"""Read an experiment file safely, apply ``--set`` overrides, validate.

Loading never executes code from the file (a ``!!python/…`` tag is an error) and never
lets the file decide how much memory or time reading it takes: at most MAX_BYTES of UTF-8
text, nested at most MAX_DEPTH deep, expanding (through YAML aliases) to at most
MAX_VALUES values. A key given twice in one mapping is an error (YAML would keep the last
silently); merge keys (``<<: *defaults``) may still be overridden. Numbers are read as
YAML 1.2 reads them: ``1e9``, ``1e-9`` and ``4e2`` are floats (YAML 1.1, PyYAML's default,
makes them strings). Every failure is one :class:`ExperimentError` naming file, key path
(or line) and reason, on one line.
"""

from __future__ import annotations

import copy
import re
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from suspctl import tree
from suspctl.config.schema import Experiment
from suspctl.config.sweep import Point
from suspctl.errors import ExperimentError

MAX_BYTES = 4 * 2**20
"""Experiment files are a few kB; a larger one (``/dev/zero``) is not read."""
MAX_DEPTH = 64
MAX_VALUES = 1_000_000

_REASONS = {
    "extra_forbidden": "unknown key",
    "missing": "required key is missing",
}

_FLOAT_TAG = "tag:yaml.org,2002:float"
_FLOAT = re.compile(r"""^(?:[-+]?[0-9][0-9_]*\.[0-9_]*(?:[eE][-+]?[0-9]+)?
                        |[-+]?[0-9][0-9_]*[eE][-+]?[0-9]+
                        |[-+]?\.[0-9][0-9_]*(?:[eE][-+]?[0-9]+)?
                        |[-+]?\.(?:inf|Inf|INF)
                        |\.(?:nan|NaN|NAN))$""", re.X)
"""A float of the YAML 1.2 core schema: a point or an exponent (``400`` stays an int)."""


class _DuplicateKey(yaml.MarkedYAMLError):
    pass


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2 floats, refusing duplicate keys and deep nesting."""

    yaml_implicit_resolvers = {
        first: [(_FLOAT_TAG, _FLOAT) if tag == _FLOAT_TAG else (tag, rx) for tag, rx in pairs]
        for first, pairs in yaml.SafeLoader.yaml_implicit_resolvers.items()}
    _depth = 0

    def compose_node(self, parent, index):
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise yaml.composer.ComposerError(
                    None, None, f"nested deeper than {MAX_DEPTH} levels",
                    self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        if isinstance(node, yaml.MappingNode):
            seen = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue
                key = self.construct_object(key_node, deep=True)
                if not isinstance(key, (str, int, float, bool)):
                    continue  # an unhashable key: construct_mapping says so
                if key in seen:
                    raise _DuplicateKey(None, None, f"key {key!r} is given twice in one "
                                        "mapping", key_node.start_mark)
                seen.add(key)
        return super().construct_mapping(node, deep)


def _expanded_size(node: yaml.Node, sizes: dict[int, int]) -> int:
    """How many values ``node`` stands for with every alias expanded (memoised: aliases
    share their node, so this takes time in the number of distinct nodes)."""
    if id(node) not in sizes:
        children = []
        if isinstance(node, yaml.SequenceNode):
            children = node.value
        elif isinstance(node, yaml.MappingNode):
            children = [n for pair in node.value for n in pair]
        sizes[id(node)] = 1 + sum(_expanded_size(c, sizes) for c in children)
    return sizes[id(node)]


def _line(mark) -> str | None:
    return f"line {mark.line + 1}, column {mark.column + 1}" if mark else None


def parse_yaml(text: str, file: str) -> Any:
    """The YAML value of ``text`` (see the module doc); errors name ``file`` and the line."""
    try:
        loader = _Loader(text)
    except yaml.reader.ReaderError as e:
        raise ExperimentError(f"YAML syntax error: character #x{e.character:04x} is not "
                              "allowed", file=file,
                              key=f"line {text[:e.position].count(chr(10)) + 1}") from None
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        if _expanded_size(node, {}) > MAX_VALUES:
            raise ExperimentError(f"expands to more than {MAX_VALUES} values through YAML "
                                  "aliases", file=file)
        return loader.construct_document(node)
    except _DuplicateKey as e:
        raise ExperimentError(e.problem, file=file, key=_line(e.problem_mark)) from None
    except yaml.constructor.ConstructorError as e:
        what = "unsafe or unknown YAML tag" if "tag" in (e.problem or "") else "YAML error"
        raise ExperimentError(f"{what} ({e.problem})", file=file,
                              key=_line(e.problem_mark)) from None
    except yaml.YAMLError as e:
        problem = " ".join((getattr(e, "problem", None) or str(e)).split())
        raise ExperimentError(f"YAML syntax error: {problem}", file=file,
                              key=_line(getattr(e, "problem_mark", None))) from None
    finally:
        loader.dispose()


def read_text(path: Path, limit: int = MAX_BYTES) -> str:
    """A user-named text file: at most ``limit`` bytes of UTF-8, or one clear error."""
    try:
        with open(path, "rb") as f:
            data = f.read(limit + 1)
    except OSError as e:
        raise ExperimentError(f"cannot read: {e.strerror}", file=str(path)) from None
    if len(data) > limit:
        raise ExperimentError(f"larger than {limit // 2**20} MiB: not a file suspctl reads",
                              file=str(path))
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise ExperimentError(f"not UTF-8 text (byte 0x{data[e.start]:02x})", file=str(path),
                              key=f"line {line}") from None


@lru_cache(maxsize=64)
def _parsed(text: str, file: str) -> Any:
    """:func:`parse_yaml`, kept for texts read again in one process (a reproduce-all reads
    each experiment file three times: PyYAML's pure-Python parser is most of a warm run's
    time); an error is raised anew each time."""
    return parse_yaml(text, file)


def read_yaml(path: Path) -> dict:
    """The file's mapping (a copy of its own); YAML syntax errors and unsafe tags name the
    line."""
    data = copy.deepcopy(_parsed(read_text(path), str(path)))
    if not isinstance(data, dict):
        raise ExperimentError("the file must hold a mapping of keys", file=str(path))
    return data


def parse_override(item: str, file: str) -> tuple[str, Any]:
    """``key.path=value`` as (key path, value parsed as a YAML scalar or flow list)."""
    path, sep, raw = item.partition("=")
    if not sep or not path:
        raise ExperimentError(f"--set needs key.path=value, got {item!r}", file=file)
    try:
        return path, parse_yaml(raw, file)
    except ExperimentError as e:
        raise ExperimentError(f"--set value {raw!r} is not valid YAML ({e.reason})",
                              file=file, key=path) from None


def apply_overrides(data: dict, overrides: list[str], file: str) -> dict:
    """``key.path=value`` (see :func:`parse_override`) into a copy of data."""
    data = copy.deepcopy(data)
    for item in overrides:
        path, value = parse_override(item, file)
        try:
            tree.put(data, path, value)
        except tree.PathError as e:
            raise ExperimentError("--set path goes through a value that is not a mapping",
                                  file=file, key=e.prefix) from None
    return data


def _key_path(loc: tuple, data: Any) -> str:
    """The error's location as a dotted path of the user's keys. Entries that are not in
    the data (union tags, pydantic's internal markers) are dropped, except the last one,
    which names a missing key."""
    parts, node = [], data
    for i, item in enumerate(loc):
        if isinstance(node, dict) and item in node:
            node = node[item]
        elif isinstance(node, list) and isinstance(item, int) and item < len(node):
            node = node[item]
        elif i < len(loc) - 1 or not _names_missing_key(item, node):
            continue
        parts.append(str(item))
    return ".".join(parts)


def _names_missing_key(item: Any, node: Any) -> bool:
    """A final loc entry absent from the data is a missing key, unless it is a union tag
    (the node's own ``type``/``model`` value) or a marker such as ``list[float]``."""
    return (isinstance(item, str) and item.isidentifier() and isinstance(node, dict)
            and item not in (node.get("type"), node.get("model")))


_NAMED_KEY = re.compile(r"^(?P<key>[A-Za-z_]\w*(?:\.\w+)+):? (?P<reason>.+)$", re.S)
"""A reason that starts with the key path it is about (an experiment-wide check:
"inputs.bump.duration is shorter than 10 time steps"): the key is taken from it."""


def _type_mismatch(err: dict) -> bool:
    """An error saying the value is not of a type (a union member it does not match:
    ``gain`` not a list of lists when it is a list of numbers). Left out when there are
    others, which say what is wrong with the member it does match."""
    return err["type"].endswith("_type")


def validate(data: dict, file: str) -> Experiment:
    try:
        experiment = Experiment.model_validate(data)
        experiment._data = data
        return experiment
    except ValidationError as e:
        errors = e.errors(include_url=False)
        if not all(_type_mismatch(err) for err in errors):
            errors = [err for err in errors if not _type_mismatch(err)]
        lines = []
        for err in errors:
            key = _key_path(err["loc"], data) or None
            reason = _REASONS.get(err["type"], err["msg"])
            if err["type"] == "union_tag_invalid":
                reason = (f"unknown {err['ctx']['discriminator'].strip(chr(39))} "
                          f"{err['ctx']['tag']!r}; known: {err['ctx']['expected_tags']}")
            if reason.startswith("Value error, "):
                reason = reason[len("Value error, "):]
            named = _NAMED_KEY.match(reason)
            if named and (key is None or named["key"].startswith(key + ".")):
                key, reason = named["key"], named["reason"]
            if (key, reason) not in lines and key not in {k for k, _ in lines}:
                lines.append((key, reason))
        key, reason = lines[0]
        more = f" (and {len(lines) - 1} more)" if len(lines) > 1 else ""
        raise ExperimentError(reason.replace("\n", " ") + more, file=file, key=key) from None


def load_experiment(path: str | Path, overrides: list[str] | None = None) -> Experiment:
    """The validated experiment in ``path`` with ``overrides`` (``key.path=value``) applied;
    every point of its sweep is validated too."""
    path = Path(path)
    data = apply_overrides(read_yaml(path), overrides or [], str(path))
    experiment = validate(data, str(path))
    sweep_points(experiment, str(path))
    return experiment


# -- the experiments of a sweep's points --------------------------------------------------
# The experiment with the point's values set (as --set sets them), without what belongs to
# the sweep as a whole (the sweep itself, the Monte Carlo samples, the published values,
# the claims and the report's plots, which read the whole sweep's metrics), and with only the
# controllers the sweep names when it names some. Two sweeps whose
# points agree on everything else share those points' designs, runs and evaluations.

_WHOLE = ("sweep", "monte_carlo", "published", "claims", "report")
"""The parts of an experiment a point does not take."""


def point_experiment(experiment: Experiment, point: Point, file: str | None) -> Experiment:
    """The point's experiment; :class:`ExperimentError` naming the sweep parameter whose
    value the experiment refuses, and why."""
    data = copy.deepcopy({k: v for k, v in experiment.data().items() if k not in _WHOLE})
    if experiment.sweep.controllers is not None:
        data["controllers"] = {c: spec for c, spec in data["controllers"].items()
                               if c in experiment.sweep.controllers}
    for key, value in point.overrides.items():
        try:
            tree.put(data, key, value)
        except tree.PathError as e:
            raise ExperimentError(f"{key} goes through {e.prefix}, which is not a mapping "
                                  "or a list with that index", file=file,
                                  key=_parameter_key(experiment, key)) from None
    try:
        return validate(data, file or experiment.name)
    except ExperimentError as e:
        where = next((k for k in point.overrides if (e.key or "").startswith(k)), None)
        raise ExperimentError(f"at point {point.name}: {e.key}: {e.reason}", file=file,
                              key=_parameter_key(experiment, where) if where else "sweep"
                              ) from None


def _parameter_key(experiment: Experiment, key: str) -> str:
    i = next(i for i, p in enumerate(experiment.sweep.parameters) if key in p.keys)
    return f"sweep.parameters.{i}.key"


def sweep_points(experiment: Experiment, file: str | None) -> dict[str, Experiment]:
    """Point name → its experiment, in the sweep's order (empty without a sweep)."""
    if experiment.sweep is None:
        return {}
    return {p.name: point_experiment(experiment, p, file) for p in experiment.sweep.points()}
