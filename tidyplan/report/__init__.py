"""HTML pages that show what episodes did: one report.html per episode and an index across many."""

from tidyplan.report.episode import episode_context, read_report, write_episode_report
from tidyplan.report.index import index_context, write_index

__all__ = ["episode_context", "index_context", "read_report", "write_episode_report", "write_index"]
