from sb3_gradfree.cem.cem import CEM
from sb3_gradfree.common.policies import MlpPolicy

__all__ = ["CEM", "MlpPolicy"]
