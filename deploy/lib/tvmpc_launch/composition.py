"""Composition files: which processes make up a run, how to start them and when they are up.

A composition is a YAML file in `deploy/compositions/` (every key is documented in
`docs/usage.md`). `load_composition()` checks the whole file (types, unknown keys, references
between processes, restart policies) and returns a `Composition`; `plan_run()` turns it plus the
command-line options into concrete `ProcessPlan`s (argv, environment), checking that every
executable and config file exists. Every problem raises `strict_yaml.FileError` naming the file,
the line and the key.
"""

import dataclasses
import json
import os
import re
import string

from tvmpc_launch import strict_yaml
from tvmpc_launch.strict_yaml import FileError

# Placeholders usable in executable, config, args, lockstep_args and env values.
PLACEHOLDERS = ("repo", "build_dir", "domain", "robot", "time_mode", "record", "scenario",
                "summary")
# Placeholders whose value exists only when the matching command-line option is given.
_OPTIONAL_PLACEHOLDERS = {"record": "--record", "scenario": "--scenario", "summary": "--summary"}
_NAME_PATTERN = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")
_SET_KEY_PATTERN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*$")
_RESTART_PATTERN = re.compile(r"^on-failure:([1-9][0-9]*)$")
TIME_MODES = ("realtime", "lockstep")
READY_MODES = ("heartbeat", "none")
DEFAULT_DDS_PROFILE = "configs/dds/loopback.xml"
DEFAULT_ROBOT = "mc"


@dataclasses.dataclass
class ProcessSpec:
    """One `processes:` entry as written in the file (placeholders not yet substituted)."""

    name: str
    executable: str
    config: str | None
    args: list
    lockstep_args: list
    env: dict
    common_args: bool
    after: list
    ready: str
    service: str
    heartbeat_timeout_s: float
    liveness_timeout_s: float
    max_restarts: int
    required: bool
    terminal: bool
    record_arg: str | None
    scenario_arg: str | None
    summary_arg: str | None
    realtime: list  # extra argv: --rt-priority N, --cpus LIST, --lock-memory (from `realtime:`)
    sets: list  # "key.path=value" overrides of the process's config file (from `set:`), passed as --set
    line: int
    key_lines: dict

    def line_of(self, key):
        return self.key_lines.get(key, self.line)

    @property
    def restart_policy(self):
        return "never" if self.max_restarts == 0 else f"on-failure:{self.max_restarts}"


@dataclasses.dataclass
class Composition:
    """A validated composition file; processes are in start order."""

    path: str
    name: str
    description: str
    robot: str
    dds_profile: str | None
    domain: int | None
    time_mode: str
    stop_grace_s: float
    processes: list

    def process(self, name):
        return next(p for p in self.processes if p.name == name)


@dataclasses.dataclass
class RunOptions:
    """Command-line choices that shape a run; None means "not given"."""

    repo: str
    build_dir: str
    domain: int
    lockstep: bool = False
    record: str | None = None
    scenario: str | None = None
    summary: str | None = None
    sets: tuple = ()  # ("process", "key.path=value") pairs from the command line, after the file's `set:`


@dataclasses.dataclass
class ProcessPlan:
    """A process ready to spawn: its spec plus the resolved command line and environment."""

    spec: ProcessSpec
    argv: list
    env: dict


def find_composition(name_or_path, repo):
    """The file for a composition name (`deploy/compositions/<name>.yaml`) or a path."""
    if os.sep in name_or_path or name_or_path.endswith((".yaml", ".yml")):
        return os.path.abspath(name_or_path)
    return os.path.join(repo, "deploy", "compositions", f"{name_or_path}.yaml")


def list_compositions(repo):
    folder = os.path.join(repo, "deploy", "compositions")
    try:
        return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml"))
    except OSError:
        return []


def _check_placeholders(reader, key, text):
    try:
        fields = [f for _, f, _, _ in string.Formatter().parse(text) if f is not None]
    except ValueError as error:
        raise reader.error(key, f"bad placeholder syntax in {text!r}: {error}") from None
    for field in fields:
        if field not in PLACEHOLDERS:
            allowed = ", ".join("{" + p + "}" for p in PLACEHOLDERS)
            raise reader.error(key, f"unknown placeholder '{{{field}}}' in {text!r} "
                                    f"(allowed: {allowed}; write {{{{ }}}} for a literal brace)")


def _read_realtime(reader):
    """`realtime: {priority: 1..99, cpus: [0, 1], lock_memory: true}` (all optional) as the shared flags every
    tvmpc executable takes; the process logs one warning per setting the OS refuses and goes on."""
    if not reader.has("realtime"):
        return []
    child = reader.child("realtime")
    argv = []
    priority = child.get_int("priority", 0, minimum=0, maximum=99)
    if priority:
        argv += ["--rt-priority", str(priority)]
    cpus = child.raw("cpus", [])
    if child.has("cpus"):
        if (not isinstance(cpus, list) or not cpus
                or any(isinstance(c, bool) or not isinstance(c, int) or c < 0 for c in cpus)
                or len(set(cpus)) != len(cpus)):
            raise child.error("cpus", f"expected a non-empty list of distinct CPU numbers >= 0, got {cpus!r}")
        argv += ["--cpus", ",".join(str(c) for c in cpus)]
    if child.get_bool("lock_memory", False):
        argv += ["--lock-memory"]
    child.finish()
    return argv


def _read_sets(reader):
    """`set: {key.path: value, ...}` as "key.path=value" texts for the executable's --set (the value written as
    JSON, which is YAML: numbers, booleans, strings and lists keep their type). The executable validates each
    exactly like the key in its file (unknown key, type, range)."""
    if not reader.has("set"):
        return []
    value = reader.raw("set")
    if not isinstance(value, dict) or not value:
        raise reader.error("set", "expected a non-empty mapping of config key paths to values")
    sets = []
    for key, item in value.items():
        if not isinstance(key, str) or not _SET_KEY_PATTERN.match(key):
            raise reader.error("set", f"{key!r} is not a config key path (names joined by '.')")
        if item is None or isinstance(item, dict):
            raise reader.error("set", f"{key}: expected a number, boolean, string or list, got "
                                      f"{'nothing' if item is None else 'a mapping'}")
        sets.append(f"{key}={json.dumps(item)}")
    return sets


def _read_process(reader, default_timeout_s):
    name = reader.get_str("name")
    if not _NAME_PATTERN.match(name):
        raise reader.error("name", f"process name {name!r} must start with a letter and hold "
                                   "only letters, digits, '_' and '-'")
    restart = reader.get_str("restart", "never")
    if restart == "never":
        max_restarts = 0
    else:
        match = _RESTART_PATTERN.match(restart)
        if not match:
            raise reader.error("restart", f"expected 'never' or 'on-failure:N' with N >= 1, "
                                          f"got {restart!r}")
        max_restarts = int(match.group(1))
    spec = ProcessSpec(
        name=name,
        executable=reader.get_str("executable"),
        config=reader.get_str("config", None),
        args=reader.get_str_list("args", []),
        lockstep_args=reader.get_str_list("lockstep_args", []),
        env=reader.get_str_map("env", {}),
        common_args=reader.get_bool("common_args", True),
        after=reader.get_str_list("after", [], allow_scalar=True),
        ready=reader.get_enum("ready", READY_MODES, "heartbeat"),
        service=reader.get_str("service", name),
        heartbeat_timeout_s=reader.get_float("heartbeat_timeout_s", default_timeout_s,
                                             minimum=0.1),
        liveness_timeout_s=reader.get_float("liveness_timeout_s", 0.0, minimum=0.0),
        max_restarts=max_restarts,
        required=reader.get_bool("required", True),
        terminal=reader.get_bool("terminal", False),
        record_arg=reader.get_str("record_arg", None),
        scenario_arg=reader.get_str("scenario_arg", None),
        summary_arg=reader.get_str("summary_arg", None),
        realtime=_read_realtime(reader),
        sets=_read_sets(reader),
        line=reader.line,
        key_lines=reader.key_lines(),
    )
    if spec.sets and (spec.config is None or not spec.common_args):
        raise reader.error("set", "overrides keys of the process's config file: needs 'config:' and "
                                  "'common_args: true' (--set is a shared flag of tvmpc executables)")
    if spec.realtime and not spec.common_args:
        raise reader.error("realtime", "needs 'common_args: true' (the settings are shared flags of tvmpc "
                                       "executables)")
    if spec.terminal and spec.max_restarts:
        raise reader.error("restart", "a terminal process ends the run when it exits, so its "
                                      "restart policy must be 'never'")
    if spec.liveness_timeout_s and spec.ready != "heartbeat":
        raise reader.error("liveness_timeout_s", "needs 'ready: heartbeat' (the launcher can "
                                                 "only watch heartbeats it waits for)")
    for key in ("executable", "config"):
        if getattr(spec, key) is not None:
            _check_placeholders(reader, key, getattr(spec, key))
    for key in ("args", "lockstep_args"):
        for item in getattr(spec, key):
            _check_placeholders(reader, key, item)
    for value in spec.env.values():
        _check_placeholders(reader, "env", value)
    reader.finish()
    return spec


def _sort_by_dependencies(reader, processes):
    """Start order: file order, except that a process starts after everything in its `after`."""
    by_name = {p.name: p for p in processes}
    ordered, placed, visiting = [], set(), []

    def visit(process):
        if process.name in placed:
            return
        if process.name in visiting:
            cycle = " -> ".join(visiting[visiting.index(process.name):] + [process.name])
            raise strict_yaml.FileError(reader.path, process.line, "processes",
                                        f"'after' dependencies form a cycle: {cycle}")
        visiting.append(process.name)
        for dependency in process.after:
            visit(by_name[dependency])
        visiting.pop()
        placed.add(process.name)
        ordered.append(process)

    for process in processes:
        visit(process)
    return ordered


def load_composition(path):
    """Reads and validates a composition file; raises FileError on the first problem."""
    if not os.path.isfile(path):
        raise FileError(path, 0, "", "no such composition file")
    data = strict_yaml.load(path)
    if data is None:
        raise FileError(path, 1, "", "the file is empty (expected a mapping with 'name' and "
                                     "'processes')")
    top = strict_yaml.Reader(path, data)
    name = top.get_str("name")
    description = top.get_str("description", "")
    robot = top.get_str("robot", DEFAULT_ROBOT)
    if not _NAME_PATTERN.match(robot):
        raise top.error("robot", f"robot name {robot!r} must start with a letter and hold only "
                                 "letters, digits, '_' and '-'")
    dds_profile = top.raw("dds_profile", DEFAULT_DDS_PROFILE)
    if dds_profile is not None and not isinstance(dds_profile, str):
        raise top.error("dds_profile", "expected a path relative to the repository or null")
    domain = top.raw("domain", "auto")
    if domain == "auto":
        domain = None
    elif isinstance(domain, bool) or not isinstance(domain, int) or not 0 <= domain <= 230:
        raise top.error("domain", f"expected 'auto' or an integer in 0..230, got {domain!r}")
    time_mode = top.get_enum("time_mode", TIME_MODES, "realtime")
    stop_grace_s = top.get_float("stop_grace_s", 5.0, minimum=0.1)
    default_timeout_s = top.get_float("heartbeat_timeout_s", 15.0, minimum=0.1)

    processes = []
    for index, (line, item) in enumerate(top.items("processes")):
        processes.append(_read_process(top.item_reader("processes", index, line, item),
                                       default_timeout_s))
    top.finish()

    seen = {}
    for index, process in enumerate(processes):
        key = f"processes[{index}]"
        if process.name in seen:
            raise FileError(path, process.line_of("name"), f"{key}.name",
                            f"duplicate process name '{process.name}'")
        seen[process.name] = process
    services = {}
    for index, process in enumerate(processes):
        key = f"processes[{index}]"
        for dependency in process.after:
            if dependency not in seen:
                raise FileError(path, process.line_of("after"), f"{key}.after",
                                f"unknown process '{dependency}' (processes: "
                                f"{', '.join(seen)})")
            if dependency == process.name:
                raise FileError(path, process.line_of("after"), f"{key}.after",
                                "a process cannot start after itself")
        if process.ready == "heartbeat":
            if process.service in services:
                raise FileError(path, process.line_of("service"), f"{key}.service",
                                f"service name '{process.service}' is also used by process "
                                f"'{services[process.service]}'; heartbeats could not be told "
                                "apart")
            services[process.service] = process.name
    for option in ("record_arg", "summary_arg"):
        owners = [p.name for p in processes if getattr(p, option)]
        if len(owners) > 1:
            raise FileError(path, seen[owners[1]].line, "processes",
                            f"only one process may have {option} (found: {', '.join(owners)})")
    return Composition(path=path, name=name, description=description, robot=robot,
                       dds_profile=dds_profile, domain=domain, time_mode=time_mode,
                       stop_grace_s=stop_grace_s,
                       processes=_sort_by_dependencies(top, processes))


def _process_error(composition, spec, key, problem):
    return FileError(composition.path, spec.line_of(key), f"process '{spec.name}'.{key}", problem)


def _substitute(composition, spec, key, text, values):
    for field in (f for _, f, _, _ in string.Formatter().parse(text) if f is not None):
        if values.get(field) is None:
            raise _process_error(composition, spec, key, f"uses {{{field}}} but "
                                 f"{_OPTIONAL_PLACEHOLDERS[field]} was not given")
    return text.format_map(values)


def _resolve_path(base, path):
    return path if os.path.isabs(path) else os.path.normpath(os.path.join(base, path))


def selected_processes(composition, options):
    """The processes this run starts: a recorder (record_arg) only with --record."""
    return [p for p in composition.processes if p.record_arg is None or options.record]


def plan_run(composition, options):
    """Concrete command lines for the run; raises FileError for options the file cannot honour,
    missing executables and missing config files."""
    time_mode = "lockstep" if options.lockstep else composition.time_mode
    values = {"repo": options.repo, "build_dir": options.build_dir,
              "domain": str(options.domain), "robot": composition.robot,
              "time_mode": time_mode, "record": options.record, "scenario": options.scenario,
              "summary": options.summary}
    for option, attribute in (("--record", "record_arg"), ("--scenario", "scenario_arg")):
        given = getattr(options, option[2:])
        if given and not any(getattr(p, attribute) for p in composition.processes):
            raise FileError(composition.path, 0, "processes",
                            f"{option} was given but no process has '{attribute}' to receive it")

    names = {p.name for p in composition.processes}
    for process, _ in options.sets:
        if process not in names:
            raise FileError(composition.path, 0, "processes",
                            f"--set {process}:...: no process named {process!r} (processes: "
                            f"{', '.join(sorted(names))})")
        spec = next(p for p in composition.processes if p.name == process)
        if spec.config is None or not spec.common_args:
            raise _process_error(composition, spec, "config",
                                 f"--set {process}:...: the process has no config file to override")
    plans = []
    for spec in selected_processes(composition, options):
        executable = _resolve_path(
            options.build_dir, _substitute(composition, spec, "executable", spec.executable,
                                           values))
        if not os.path.isfile(executable):
            raise _process_error(composition, spec, "executable",
                                 f"executable not found: {executable} (is it built in "
                                 f"{options.build_dir}?)")
        if not os.access(executable, os.X_OK):
            raise _process_error(composition, spec, "executable",
                                 f"not executable: {executable}")
        argv = [executable]
        if spec.config is not None:
            config = _resolve_path(options.repo,
                                   _substitute(composition, spec, "config", spec.config, values))
            if not os.path.isfile(config):
                raise _process_error(composition, spec, "config",
                                     f"config file not found: {config}")
            argv += ["--config", config]
        if spec.common_args:
            argv += ["--robot", composition.robot, "--domain", str(options.domain)]
            argv += spec.realtime
        for text in list(spec.sets) + [text for process, text in options.sets if process == spec.name]:
            argv += ["--set", text]
        argv += [_substitute(composition, spec, "args", a, values) for a in spec.args]
        if time_mode == "lockstep":
            argv += [_substitute(composition, spec, "lockstep_args", a, values)
                     for a in spec.lockstep_args]
        for option, attribute in (("record", "record_arg"), ("scenario", "scenario_arg"),
                                  ("summary", "summary_arg")):
            flag = getattr(spec, attribute)
            if flag and getattr(options, option):
                argv += [flag, os.path.abspath(getattr(options, option))]
        env = {k: _substitute(composition, spec, "env", v, values) for k, v in spec.env.items()}
        plans.append(ProcessPlan(spec=spec, argv=argv, env=env))
    return plans


def dds_profile_uri(composition, repo):
    """The CYCLONEDDS_URI value for the composition, or None; raises if the file is missing."""
    if composition.dds_profile is None:
        return None
    path = _resolve_path(repo, composition.dds_profile)
    if not os.path.isfile(path):
        raise FileError(composition.path, 0, "dds_profile", f"DDS profile not found: {path}")
    return "file://" + path
