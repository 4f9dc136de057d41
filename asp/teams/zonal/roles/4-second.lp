% A second "second" player for six a side (ssl-b): as 2-second.lp.
#include "2-second.lp".
