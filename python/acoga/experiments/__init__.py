"""Many runs and what they show: experiments on one case (``experiment``), run records on disk
(``records``), the thesis's performance indexes (``indexes``) and their tables (``tables``),
campaigns of many cases on threads or a Dask cluster (``campaign``, ``campaign_run``,
``campaign_summary``, ``runlog``), and the reproduction of the thesis (``report``). Builds on
the planners, the map formats and the plots; the command line builds on it."""

from .._internal import lazy_submodules

# acoga.experiments.report and the rest on first use, as the package's own subpackages.
__getattr__, __dir__ = lazy_submodules(__name__, __path__)
