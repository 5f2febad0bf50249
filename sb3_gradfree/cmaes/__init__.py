from sb3_gradfree.cmaes.cmaes import CMAES
from sb3_gradfree.common.policies import MlpPolicy

__all__ = ["CMAES", "MlpPolicy"]
