% The zonal team's goalkeeper: the paper team's own (guard the goal; the
% reactive clearance in common.lp clears a ball at its front).
#include "../common.lp".

desire(keep, 1).
intention(keep, guard).
intention(commit, guard).
