% =============================================================================
% The deliberation encoding of the BDI architecture (specs/semantics.md).
%
% The compiler (python/bdi/compiler.py) adds the agent's own rules, rewritten into
% the input predicates documented in interface.lp, exactly one selection policy
% (step 5): select-aggregate.lp (the default) or select-optimize.lp, and the
% output, show.lp. The files below follow the deliberative cycle of section 4.4.
% =============================================================================

#include "interface.lp".    % Input: the agent's rules, as the compiler rewrites them
#include "running.lp".      % Step 1: the percept and the running plan (externals)
#include "admissible.lp".   % Step 1: percepts outside the admissible perceptions
#include "justified.lp".    % Step 3: justified desires (Def. 4)
#include "applicable.lp".   % Steps 2 and 4: applicable reactive rules and intentions (Def. 6)
