"""Monte Carlo studies: a jump whose parameters are uncertain, sampled, simulated and summarised.

Each uncertain :class:`~skydyn.spec.JumpSpec` field gets a :class:`Distribution`;
:func:`run_montecarlo` draws the samples, simulates every jump with the compiled
engine (:mod:`skydyn.engine`) and reports percentiles of the outcomes with
confidence intervals, and the probability of exceeding thresholds.

>>> from skydyn.spec import JumpSpec
>>> study = run_montecarlo(JumpSpec(exit_altitude=1500.0, deploy_altitude=800.0),
...                        [Distribution.normal("mass", 80.0, 5.0)], samples=50, seed=1, workers=1)
>>> study.samples["impact_speed"].shape
(50,)

The modules: :mod:`.distributions` (the distributions, their sampling and support checks),
:mod:`.settings` (a scenario file's ``[montecarlo]`` table), :mod:`.run` (seeded blocks of
samples, simulated in batches; its docstring says how results stay reproducible),
:mod:`.statistics` (percentiles and exceedance probabilities with their intervals),
:mod:`.report` (:class:`MonteCarloResult`: its table, JSON-ready data and sample files),
:mod:`.outputs` (the outcomes summarised) and :mod:`.wind_levels` (a wind profile's levels, each
with its own error). Figures are drawn by :mod:`skydyn.plotting.montecarlo`.
"""

from .distributions import DISTRIBUTIONS, MAX_SIGMA, TAIL_SDS, Distribution, check_support
from .outputs import INPUT, OUTPUTS
from .report import MonteCarloResult
from .run import BLOCK, check_scheduler_address, run_montecarlo
from .settings import MAX_SAMPLES, MonteCarloSettings, parse_montecarlo
from .statistics import CONFIDENCE, PERCENTILES, Exceedance, Percentile
from .wind_levels import WindLevels

__all__ = [
    "BLOCK",
    "CONFIDENCE",
    "DISTRIBUTIONS",
    "INPUT",
    "MAX_SAMPLES",
    "MAX_SIGMA",
    "OUTPUTS",
    "PERCENTILES",
    "TAIL_SDS",
    "Distribution",
    "Exceedance",
    "MonteCarloResult",
    "MonteCarloSettings",
    "Percentile",
    "WindLevels",
    "check_scheduler_address",
    "check_support",
    "parse_montecarlo",
    "run_montecarlo",
]
