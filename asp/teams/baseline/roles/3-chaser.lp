% Another chaser: the same rules as shirt number 1.
#include "1-chaser.lp".
