% A baseline field player (shirts 4 and 5 play in leagues of six a side, ssl-b): go
% for the ball and shoot, whatever happens.
#include "1-chaser.lp".
