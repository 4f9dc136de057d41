% =============================================================================
% Input: the agent's rules as the compiler rewrites them.
%
% Rule indexes are 1-based and follow rule order (files in the order given, then
% line, then column). Desire rules and constraints are numbered on their own;
% intention and reactive rules share one numbering, the RuleIndex of the output.
% =============================================================================

%*
#_desire_rule(I, D, Imp)
Desire rule I, `desire(D, Imp) :- Just.`, has a justification that holds.
Args:
    - I: index of the desire rule.
    - D: the desire, a term (`attack`, `mark(y1)`).
    - Imp: its importance, an integer.
*%
#defined _desire_rule/3.

%*
#_intention_rule(R, K, P)
Intention rule R, `intention(K, P) :- Guard.`, has a guard that holds, including
its running-plan precondition `running(C)` if it has one.
Args:
    - R: index of the rule among intention and reactive rules.
    - K: the desire the rule achieves.
    - P: the plan it proposes.
*%
#defined _intention_rule/3.

%*
#_reaction_rule(R, P)
Reactive rule R, `reaction(P) :- Guard.`, has a guard that holds.
*%
#defined _reaction_rule/2.

%*
#_candidate(N, R, P, Imp)
A fact: the N-th candidate of step 5 (N = 1, 2, ...), in the order of
_candidate_key (select-aggregate.lp): plan P of rule R, with importance Imp, or
`none` for a reactive rule. The compiler finds the candidates by grounding the
program once without them: every instance of _applicable/3 and _reaction_rule/2
that can be true for some percept and running plan (python/bdi/compiler.py).
Only the aggregate selection has candidates.
*%
#defined _candidate/4.

%*
#_inadmissible(C, Vars)
The body of admissible-perception constraint C holds for the variable bindings
Vars (a tuple, in order of first appearance): the percept cannot occur.
*%
#defined _inadmissible/2.

%*
#_exists_S_K(V1, ..., Vn)
Part K of the S-th rule the compiler split (projection of local variables,
specs/semantics.md) holds for some values of its own variables, given the
values V1, ..., Vn of those it shares with the rule's head. Each is defined by
its part alone and stands in the rule for it; the encoding reads none of them.
*%
