from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.zeroth_order.zeroth_order import ZerothOrder

__all__ = ["MlpPolicy", "ZerothOrder"]
