"""Modified copies of a shipped composition, for benchmarks and tests: extra simulator arguments (e.g. another
integrator), real-time settings (`realtime:` keys, docs/usage.md) for the per-tick processes, and edited copies of
processes' config files (e.g. 1 kHz ticks, TICK_1KHZ).

    path = write_variant("sim_trot", repo, out_dir, sim_args=["--integrator", "cpodes"], realtime=RT_SCHED,
                         config_sets=TICK_1KHZ)
"""

import os

import yaml

from . import composition as comp

# SCHED_FIFO for the per-tick chain: simulator (or hardware bridge) alone on CPU 0, WBC and estimator on CPU 1,
# memory locked; the planner at a lower FIFO priority on any CPU (its solves must not wait behind CPU-bound
# work, and the per-tick processes preempt it); the commander and recorder on the normal scheduler.
RT_SCHED = {
    "sim_bridge": {"priority": 80, "cpus": [0], "lock_memory": True},
    "hw_bridge": {"priority": 80, "cpus": [0], "lock_memory": True},
    "wbc": {"priority": 80, "cpus": [1], "lock_memory": True},
    "state_estimator": {"priority": 79, "cpus": [1], "lock_memory": True},
    "mpc_planner": {"priority": 50, "lock_memory": True},
}


# 1 kHz ticks (time.tick_s 0.001) for the sim_trot processes: the simulator's tick, the estimator's nominal period,
# the WBC's rate and the planner's tick rate, with the plan period doubled in ticks so that dt_MPC stays 0.026 s.
TICK_1KHZ = {
    "sim_bridge": {"time.tick_s": 0.001},
    "state_estimator": {"tick_s": 0.001},
    "mpc_planner": {"control_rate_hz": 1000.0, "mpc_period_ticks": 26},
    "wbc": {"rate_hz": 1000.0, "planner.mpc_period_ticks": 26},
}


def _edited_config(path, sets, out_path):
    """Writes a copy of the config file `path` with each dotted key of `sets` replaced (the key must exist) and
    every relative `*_file` value made absolute against the original file's folder (they are relative to the file)."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    for dotted, value in sets.items():
        node, keys = data, dotted.split(".")
        for key in keys[:-1]:
            node = node[key]
        if keys[-1] not in node:
            raise KeyError(f"{path}: no key {dotted}")
        node[keys[-1]] = value

    def absolute_paths(node):
        for key, value in node.items():
            if isinstance(value, dict):
                absolute_paths(value)
            elif key.endswith("_file") and isinstance(value, str) and not os.path.isabs(value):
                node[key] = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), value))

    absolute_paths(data)
    with open(out_path, "w", encoding="utf-8") as f:
        yaml.safe_dump(data, f, sort_keys=False)


def write_variant(name, repo, out_dir, sim_args=None, realtime=None, config_sets=None):
    """Writes <out_dir>/<composition name>_variant.yaml: the composition `name` (a name in deploy/compositions or
    a path) with `sim_args` appended to the sim_bridge process's args, for each process named in `realtime` that
    `realtime:` mapping, and for each process named in `config_sets` ({process: {dotted.key: value}}) an edited
    copy of its config file (<out_dir>/<process>_<file name>). Returns the path."""
    with open(comp.find_composition(name, repo), encoding="utf-8") as f:
        data = yaml.safe_load(f)
    for process in data["processes"]:
        if sim_args and process["name"] == "sim_bridge":
            process["args"] = list(process.get("args", [])) + list(sim_args)
        if realtime and process["name"] in realtime:
            process["realtime"] = dict(realtime[process["name"]])
        if config_sets and process["name"] in config_sets:
            source = process["config"] if os.path.isabs(process["config"]) else os.path.join(repo, process["config"])
            target = os.path.join(out_dir, f"{process['name']}_{os.path.basename(source)}")
            _edited_config(source, config_sets[process["name"]], target)
            process["config"] = target
    path = os.path.join(out_dir, f"{data['name']}_variant.yaml")
    with open(path, "w", encoding="utf-8") as f:
        yaml.safe_dump(data, f, sort_keys=False)
    return path
