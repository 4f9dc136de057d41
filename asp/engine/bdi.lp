% =============================================================================
% The deliberation encoding of the BDI architecture (specs/semantics.md): the
% whole program is this file and the agent's own rules, which the compiler
% (python/bdi/compiler.py) rewrites into the input predicates of interface.lp.
% The files below follow the deliberative cycle of section 4.4.
% =============================================================================

#include "interface.lp".          % Input: the agent's rules, as the compiler rewrites them
#include "running.lp".            % Step 1: the percept and the running plan (externals)
#include "admissible.lp".         % Step 1: percepts outside the admissible perceptions
#include "justified.lp".          % Step 3: justified desires (Def. 4)
#include "applicable.lp".         % Steps 2 and 4: applicable reactive rules and intentions
#include "select-aggregate.lp".   % Step 5: selection by aggregates, or ...
#include "select-optimize.lp".    % Step 5: ... selection by optimisation
#include "show.lp".               % Output: the atoms a cycle reports

%*
#const _selection
The selection policy of step 5: `aggregate` (the default, measured faster) or
`optimize`. Exactly one of the two select files has rules that ground; the
other grounds to nothing. Set it with `-c _selection=optimize` (or, as `bdi
compile --selection optimize` writes, `#const _selection = optimize. [override]`).
*%
#const _selection = aggregate.

% - _policy/1 -----------------------------------------------------------------
% The selection policy in force.
_policy(_selection).
