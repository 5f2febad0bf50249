from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.snes.snes import SNES

__all__ = ["SNES", "MlpPolicy"]
