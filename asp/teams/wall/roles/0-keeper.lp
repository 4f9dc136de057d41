% The wall team's goalkeeper: the paper team's own (guard the goal; the
% reactive clearance in common.lp clears a ball at its front). Keeping its goal
% matters more to it than any desire of the field players.
#const myZone = myPenArea.
#const myLane = center.
#include "../common.lp".

desire(keep, 25).
intention(keep, guard).
