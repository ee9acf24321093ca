"""The machine a run measured: CPU model, core count, OS (for the report's header)."""

import os
import platform
import subprocess


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def physical_cores():
    """Distinct (physical id, core id) pairs in /proc/cpuinfo, or None."""
    cores, physical, core = set(), None, None
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            for line in f:
                key, _, value = line.partition(":")
                key = key.strip()
                if key == "physical id":
                    physical = value.strip()
                elif key == "core id":
                    core = value.strip()
                elif not key and physical is not None and core is not None:
                    cores.add((physical, core))
                    physical = core = None
    except OSError:
        return None
    if physical is not None and core is not None:
        cores.add((physical, core))
    return len(cores) or None


def os_name():
    try:
        with open("/etc/os-release", encoding="utf-8") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    return line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    return platform.system()


def load_average():
    """The 1-, 5- and 15-minute load averages (os.getloadavg, as `uptime` prints them), or None.
    On a shared machine other processes' load slows every measurement; the report states it."""
    try:
        return [round(value, 2) for value in os.getloadavg()]
    except OSError:
        return None


def source_revision(root):
    """{commit, modified}: the checkout's commit (`git rev-parse --short HEAD`) and whether tracked
    files differ from it; None outside a git checkout or without git."""
    try:
        commit = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                check=True).stdout.strip()
        changes = subprocess.run(["git", "-C", root, "status", "--porcelain", "--untracked-files=no"],
                                 capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None
    return {"commit": commit, "modified": bool(changes)}


def describe():
    """{cpu, logical_cpus, physical_cores, os, kernel, python}"""
    return {"cpu": cpu_model(), "logical_cpus": os.cpu_count(), "physical_cores": physical_cores(),
            "os": os_name(), "kernel": platform.release(), "python": platform.python_version()}
