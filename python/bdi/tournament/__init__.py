"""Tournaments that decide whether one team is stronger than another (specs/tournament.md).

Every seed is played twice, the sides swapped; a pair's score is the sum of its two match
scores for the first team (win 1, draw 0.5, loss 0). The pairs are counted in a pentanomial
(bdi.sprt), which gives the Elo difference with its interval and the sequential probability
ratio test that stops the tournament as soon as the answer is known. Matches run on Ray.

* ``plan``: what a tournament plays: its teams (shipped with every match, content-hashed), its
  matches, and the function a worker runs to play one;
* ``results``: the results file (one JSON line per match), resumption, and the standing of
  the pairs played;
* ``runner``: playing the matches on Ray (or in this process) and stopping on the verdict;
* ``report``: the summary text, summary.json and the plot.
"""

from .plan import MatchSpec, TeamBundle, TournamentSpec, play_match
from .report import summary_text
from .results import ResultsFile, Standing, standing
from .runner import InProcessRunner, RayRunner, Tournament, run_tournament

__all__ = ["InProcessRunner", "MatchSpec", "RayRunner", "ResultsFile", "Standing", "TeamBundle",
           "Tournament", "TournamentSpec", "play_match", "run_tournament", "standing",
           "summary_text"]
