from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.pgpe.pgpe import PGPE

__all__ = ["PGPE", "MlpPolicy"]
