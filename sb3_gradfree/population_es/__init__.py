from sb3_gradfree.common.policies import MlpPolicy
from sb3_gradfree.population_es.population_es import PopulationES

__all__ = ["MlpPolicy", "PopulationES"]
