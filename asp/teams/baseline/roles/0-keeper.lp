% The baseline goalkeeper: always between the ball and the goal.
#include "../common.lp".

desire(keep, 1).
intention(keep, guard).
