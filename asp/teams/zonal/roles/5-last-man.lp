% A second last man for six a side (ssl-b): as 3-last-man.lp.
#include "3-last-man.lp".
