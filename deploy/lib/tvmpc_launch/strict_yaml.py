"""Strict YAML reading for launcher files: line numbers, duplicate keys, unknown keys.

`load(path)` parses a file with PyYAML's safe loader, rejects duplicate keys, and returns plain
dict/list values that remember the line of every key and item. `Reader` walks such a mapping the
way `tvmpc::config::Node` does in C++: typed getters, defaults, and `finish()` that rejects keys
nobody read. Every failure raises `FileError`, whose text is one line:
`<file>:<line>: <key path>: <problem>`.
"""

import yaml


class FileError(Exception):
    """A problem in a launcher file; str() is a one-line message naming file, line and key."""

    def __init__(self, path, line, key_path, problem):
        self.path = path
        self.line = line
        self.key_path = key_path
        self.problem = problem
        where = f"{path}:{line}" if line else str(path)
        key = f" {key_path}:" if key_path else ""
        super().__init__(f"{where}:{key} {problem}")


class _LineDict(dict):
    """A mapping that remembers the 1-based line of its start and of each key."""

    line = 0
    key_lines = None


class _LineList(list):
    """A sequence that remembers the 1-based line of its start and of each item."""

    line = 0
    item_lines = None


class _StrictLoader(yaml.SafeLoader):
    pass


def _construct_mapping(loader, node):
    result = _LineDict()
    result.line = node.start_mark.line + 1
    result.key_lines = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            raise yaml.MarkedYAMLError(problem=f"keys must be strings, got {key!r}",
                                       problem_mark=key_node.start_mark)
        if key in result:
            raise yaml.MarkedYAMLError(problem=f"duplicate key '{key}'",
                                       problem_mark=key_node.start_mark)
        result[key] = loader.construct_object(value_node, deep=True)
        result.key_lines[key] = key_node.start_mark.line + 1
    return result


def _construct_sequence(loader, node):
    result = _LineList(loader.construct_object(child, deep=True) for child in node.value)
    result.line = node.start_mark.line + 1
    result.item_lines = [child.start_mark.line + 1 for child in node.value]
    return result


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def load(path):
    """Parses `path`; raises FileError on a missing file or a YAML syntax error."""
    try:
        with open(path, encoding="utf-8") as stream:
            text = stream.read()
    except OSError as error:
        raise FileError(path, 0, "", f"cannot read file: {error.strerror}") from None
    try:
        return yaml.load(text, Loader=_StrictLoader)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = mark.line + 1 if mark else 0
        problem = " ".join(p for p in (error.context, error.problem) if p)
        raise FileError(path, line, "", f"YAML syntax error: {problem}") from None
    except yaml.YAMLError as error:
        raise FileError(path, 0, "", f"YAML error: {error}") from None


def _type_name(value):
    if value is None:
        return "null"
    return {bool: "boolean", int: "integer", float: "number", str: "string",
            _LineDict: "mapping", dict: "mapping", _LineList: "list", list: "list"}.get(
                type(value), type(value).__name__)


class Reader:
    """Typed, strict access to one YAML mapping; tracks which keys were read."""

    _MISSING = object()

    def __init__(self, path, mapping, key_path="", line=0):
        self.path = path
        self.key_path = key_path
        if not isinstance(mapping, dict):
            raise FileError(path, getattr(mapping, "line", line), key_path,
                            f"expected a mapping, got {_type_name(mapping)}")
        self._mapping = mapping
        self._read = set()
        self.line = getattr(mapping, "line", line)

    def error(self, key, problem):
        """A FileError for `key` of this mapping (or for the mapping itself if key is None)."""
        return FileError(self.path, self.line_of(key), self._join(key), problem)

    def line_of(self, key):
        lines = getattr(self._mapping, "key_lines", None) or {}
        return lines.get(key, self.line)

    def key_lines(self):
        """{key: line} of this mapping (empty if the mapping did not come from a file)."""
        return dict(getattr(self._mapping, "key_lines", None) or {})

    def has(self, key):
        return key in self._mapping

    def raw(self, key, default=_MISSING):
        """The value of `key` unchecked; raises if missing and no default is given."""
        self._read.add(key)
        if key not in self._mapping:
            if default is Reader._MISSING:
                raise self.error(None, f"missing required key '{key}'")
            return default
        return self._mapping[key]

    def get_str(self, key, default=_MISSING):
        value = self.raw(key, default)
        if key in self._mapping and not isinstance(value, str):
            raise self.error(key, f"expected a string, got {_type_name(value)} {value!r}")
        return value

    def get_bool(self, key, default=_MISSING):
        value = self.raw(key, default)
        if key in self._mapping and not isinstance(value, bool):
            raise self.error(key, f"expected true or false, got {_type_name(value)} {value!r}")
        return value

    def get_int(self, key, default=_MISSING, minimum=None, maximum=None):
        value = self.raw(key, default)
        if key in self._mapping:
            if isinstance(value, bool) or not isinstance(value, int):
                raise self.error(key, f"expected an integer, got {_type_name(value)} {value!r}")
            self._check_range(key, value, minimum, maximum)
        return value

    def get_float(self, key, default=_MISSING, minimum=None, maximum=None):
        value = self.raw(key, default)
        if key in self._mapping:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise self.error(key, f"expected a number, got {_type_name(value)} {value!r}")
            value = float(value)
            self._check_range(key, value, minimum, maximum)
        return value

    def get_enum(self, key, choices, default=_MISSING):
        value = self.raw(key, default)
        if key in self._mapping and value not in choices:
            allowed = ", ".join(f"'{c}'" for c in choices)
            raise self.error(key, f"expected one of {allowed}, got {value!r}")
        return value

    def get_str_list(self, key, default=_MISSING, allow_scalar=False):
        """A list of strings; with allow_scalar a single string counts as a one-item list."""
        value = self.raw(key, default)
        if key not in self._mapping:
            return list(value)
        if allow_scalar and isinstance(value, str):
            return [value]
        if not isinstance(value, list):
            raise self.error(key, f"expected a list of strings, got {_type_name(value)}")
        for index, item in enumerate(value):
            if isinstance(item, bool) or not isinstance(item, (str, int, float)):
                raise self.error(key, f"item {index}: expected a string, got {_type_name(item)}")
        return [str(item) for item in value]

    def get_str_map(self, key, default=_MISSING):
        value = self.raw(key, default)
        if key not in self._mapping:
            return dict(value)
        child = self.child(key)
        result = {}
        for name in value:
            result[name] = child.get_str(name)
        child.finish()
        return result

    def child(self, key):
        """A Reader for the mapping at `key` (required)."""
        return Reader(self.path, self.raw(key), self._join(key), self.line_of(key))

    def items(self, key):
        """(line, item) pairs of the list at `key` (required, non-empty)."""
        value = self.raw(key)
        if not isinstance(value, list):
            raise self.error(key, f"expected a list, got {_type_name(value)}")
        if not value:
            raise self.error(key, "expected a non-empty list")
        lines = getattr(value, "item_lines", None) or [self.line_of(key)] * len(value)
        return list(zip(lines, value))

    def item_reader(self, key, index, line, item):
        return Reader(self.path, item, f"{self._join(key)}[{index}]", line)

    def finish(self):
        """Raises for the first key that was never read (a typo or an unsupported option)."""
        for key in self._mapping:
            if key not in self._read:
                known = ", ".join(sorted(self._read))
                raise self.error(key, f"unknown key '{key}' (known keys here: {known})")

    def _join(self, key):
        if key is None:
            return self.key_path
        return f"{self.key_path}.{key}" if self.key_path else key

    def _check_range(self, key, value, minimum, maximum):
        if minimum is not None and value < minimum:
            raise self.error(key, f"expected a value >= {minimum}, got {value}")
        if maximum is not None and value > maximum:
            raise self.error(key, f"expected a value <= {maximum}, got {value}")
