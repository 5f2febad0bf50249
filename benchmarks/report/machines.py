"""Which machine a record's seconds were measured on: seconds compare only between records of one machine."""

from __future__ import annotations

import hashlib
from collections import Counter

import numpy as np

#: the machine of a record resumed on another machine than it started on: its seconds compare with nothing
MIXED = "mixed machines"


def machine_label(machine: str) -> str:
    """A record's ``machine`` (cores, CPU model, operating system and kernel) as the tables name it: the CPU model's
    short name and four hex digits of a hash of the whole, e.g. ``EPYC-1a2b``. Machines with one CPU model name still
    differ several-fold in speed, so each gets its own label; the label is a function of the record alone, stable."""
    cpu = machine.split(", ")[1] if machine.count(", ") >= 2 else machine
    short = next((name for name in ("EPYC", "Xeon", "Ryzen", "Core") if name in cpu), cpu.split()[0])
    return f"{short}-{hashlib.sha1(machine.encode()).hexdigest()[:4]}"


def machine_of(record: dict) -> str:
    """The machine a record's seconds were measured on (:func:`machine_label`; a record says where it ran,
    ``machine``), with its torch threads where more than one, or :data:`MIXED` for a run resumed on another machine.
    Records before ``machines`` was stored were never resumed on another machine: their checkpoints stayed on it."""
    machines = set(record.get("machines", [record["machine"]]))
    if len(machines) != 1:
        return MIXED
    threads = record.get("torch_threads", 1)  # a run on more threads counts their CPU seconds: another yardstick
    return machine_label(machines.pop()) + ("" if threads == 1 else f", {threads} torch threads")


def machine_text(machine: str) -> str:
    """A record's ``machine`` as the written outputs name it: cores, CPU model and label (no kernel)."""
    return f"{machine_description(machine)}, {machine_label(machine)}"


def machine_description(machine: str) -> str:
    """Cores and CPU model of a record's ``machine`` (without its kernel, which only the records keep)."""
    return ", ".join(machine.split(", ")[:2])


def machine_conditions(records: list[dict]) -> dict:
    """The median over the records (those that store them) of the machine's speed yardstick and its load during the
    run: a row's seconds compare only with rows measured on a machine of similar speed and load."""
    speeds = [record["machine_speed"]["python_ms"] for record in records if "machine_speed" in record]
    loads = [record["load_1min_median"] for record in records if record.get("load_1min_median") is not None]
    return {
        "machines": sorted({machine_of(record) for record in records}),
        "python_ms": float(np.median(speeds)) if speeds else None,
        "load_1min": float(np.median(loads)) if loads else None,
    }


def machines_line(*record_sets: dict[str, list[dict]]) -> str:
    """Each machine label of the records with the cores and CPU model it names."""
    machines = {
        machine_of(record): record["machine"]
        for runs in record_sets
        for records in runs.values()
        for record in records
        if machine_of(record) != MIXED
    }
    described = (f"{label} = {machine_description(machine)}" for label, machine in sorted(machines.items()))
    return "Machines of the records: " + "; ".join(described) + "."


def on_machine(records: list[dict], machine: str) -> list[dict]:
    return [record for record in records if machine_of(record) == machine]


def split_by_machine(runs: dict[str, list[dict]]) -> dict[str, list[dict]]:
    """The runs, each run whose records were measured on several machines as one entry per machine ("name, machine
    BUILD"): seconds compare only between records of one machine, so no row of seconds mixes them."""
    split: dict[str, list[dict]] = {}
    for name, records in runs.items():
        machines = sorted({machine_of(record) for record in records})
        if len(machines) == 1:
            split[name] = records
            continue
        for machine in machines:
            split[f"{name}, machine {machine}"] = on_machine(records, machine)
    return split


def most_seeds_machine(records: list[dict], among: list[dict] | None = None) -> tuple[str, int] | None:
    """The machine that ran most of ``records`` (only machines that also ran one of ``among``, if given), with its
    count; None where there is none (runs resumed on another machine count for none)."""
    counts = Counter(machine_of(record) for record in records if among is None or on_machine(among, machine_of(record)))
    counts.pop(MIXED, None)
    return counts.most_common(1)[0] if counts else None


def seconds_records(records: list[dict], among: list[dict] | None = None) -> tuple[list[dict], str]:
    """The records whose seconds a suite row shows, those of the machine that ran most of its seeds (only machines
    that also ran one of ``among``, if given and any did), and a note that names that machine where other seeds ran
    elsewhere (no records: every seed was resumed on another machine)."""
    most = (among is not None and most_seeds_machine(records, among)) or most_seeds_machine(records)
    if most is None:
        return [], f" ({MIXED})"
    machine, count = most
    if count == len(records):
        return records, ""
    return on_machine(records, machine), f" ({count} of {len(records)} seeds, machine {machine})"
