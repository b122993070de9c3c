"""softjump's dm_control tasks, loaded the way `dm_control.suite` loads its own.

Each domain is a module `tasks/<domain>.py` (imported as `softjump.tasks.<domain>`) defining
`SUITE = containers.TaggedTasks()`; `_DOMAINS` lists them, as dm_control's suite lists its own.
"""

from __future__ import annotations

import collections
import inspect
import types
from typing import Any

from softjump.tasks import bhsba, crawler, gripper, jumper
from softjump.validation import InputError

# The domains, listed explicitly (dm_control's suite does the same): name -> task module.
_DOMAINS = {
    "bhsba": bhsba,
    "crawler": crawler,
    "gripper": gripper,
    "jumper": jumper,
}


def _get_tasks(tag: str | None) -> tuple[tuple[str, str], ...]:
    result = []
    for domain_name in sorted(_DOMAINS):
        suite = _DOMAINS[domain_name].SUITE
        tasks = suite if tag is None else suite.tagged(tag)
        result.extend((domain_name, task_name) for task_name in sorted(tasks))
    return tuple(result)


def _tasks_by_domain(tasks: tuple[tuple[str, str], ...]) -> dict[str, tuple[str, ...]]:
    by_domain = collections.defaultdict(list)
    for domain_name, task_name in tasks:
        by_domain[domain_name].append(task_name)
    return {k: tuple(v) for k, v in by_domain.items()}


ALL_TASKS = _get_tasks(tag=None)
BENCHMARKING = _get_tasks("benchmarking")
EASY = _get_tasks("easy")
HARD = _get_tasks("hard")
# Tasks whose reward tints the `self` / `effector` / `target` materials (models/common/
# materials.xml) when `visualize_reward` is set, as dm_control's REWARD_VIZ: every one.
REWARD_VIZ = ALL_TASKS
TASKS_BY_DOMAIN = _tasks_by_domain(ALL_TASKS)


def domains() -> tuple[str, ...]:
    return tuple(sorted(_DOMAINS))


def domain_module(domain_name: str) -> types.ModuleType:
    """The task module of a domain (its SUITE, Physics, POLICIES); InputError if unknown."""
    if domain_name not in _DOMAINS:
        raise InputError(f"unknown domain {domain_name!r}; known domains: {list(domains())}")
    return _DOMAINS[domain_name]


def policies(domain_name: str) -> dict:
    """The domain's scripted policies, `{task: factory(env) -> policy(time_step) -> action}`."""
    return dict(getattr(domain_module(domain_name), "POLICIES", {}))


def load(
    domain_name: str,
    task_name: str,
    task_kwargs: dict[str, Any] | None = None,
    environment_kwargs: dict[str, Any] | None = None,
    visualize_reward: bool = False,
):
    """A `control.Environment` for (domain_name, task_name); ValueError names an unknown one."""
    return build_environment(
        domain_name, task_name, task_kwargs, environment_kwargs, visualize_reward
    )


def build_environment(
    domain_name: str,
    task_name: str,
    task_kwargs: dict[str, Any] | None = None,
    environment_kwargs: dict[str, Any] | None = None,
    visualize_reward: bool = False,
):
    if domain_name not in _DOMAINS:
        raise InputError(f"unknown domain {domain_name!r}; known domains: {list(domains())}")
    suite = _DOMAINS[domain_name].SUITE
    if task_name not in suite:
        raise InputError(
            f"unknown task {task_name!r} in domain {domain_name!r}; known: {sorted(suite)}"
        )
    task_kwargs = dict(task_kwargs or {})
    if environment_kwargs is not None:
        task_kwargs["environment_kwargs"] = environment_kwargs
    factory = suite[task_name]
    accepted = inspect.signature(factory).parameters
    unknown = [k for k in task_kwargs if k not in accepted]
    if unknown:
        raise InputError(
            f"task {domain_name}/{task_name} takes no argument(s) {unknown}; it takes "
            f"{sorted(accepted)}"
        )
    env = factory(**task_kwargs)
    env.task.visualize_reward = visualize_reward
    return env
