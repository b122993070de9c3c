"""softjump's dm_control task modules, one per domain (`jumper`, `gripper`, `crawler`, `bhsba`).

They live in the repository's top-level `tasks/` (the design card's layout) and the wheel ships
them inside this package; the package's search path is wherever `paths.tasks_dir()` finds them,
so `from softjump.tasks import jumper` works the same in a checkout and in an installed wheel.
"""

from softjump import paths

__path__ = [str(paths.tasks_dir())]
