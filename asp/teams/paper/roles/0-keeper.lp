% The paper team's goalkeeper: guard the goal; with the ball at its front in our
% penalty area, clear it (the paper's reactive rule, in common.lp). It never goes
% for a ball it does not hold: a keeper off its line concedes.
#include "../common.lp".

desire(keep, 1).
intention(keep, guard).
intention(defend, guard).
intention(commit, guard).
