"""draggn: command a robot in plain English (DRAGGN, Karamcheti et al. 2017)."""

__version__ = "0.1.0"


def _register_gymnasium_env() -> None:
    """Make ``gymnasium.make("draggn/CleanupWorld-v0")`` work after ``import draggn``.

    Only Gymnasium's registry is imported here; the environment module (and everything it
    needs) loads when the environment is first made, so ``import draggn`` stays cheap.
    """
    try:
        from gymnasium.envs.registration import register, registry
    except ImportError:  # Gymnasium is a dependency, but draggn works without the env
        return
    if "draggn/CleanupWorld-v0" not in registry:
        register(id="draggn/CleanupWorld-v0", entry_point="draggn.world.env:CleanupWorldEnv")


_register_gymnasium_env()
