% =============================================================================
% Output: the atoms one deliberation cycle reports, and nothing else.
% =============================================================================
#show.

%*
#justified(D, Imp)
[D, Imp] is a justified desire (Def. 4).
*%
#show justified(D, I) : _justified(D, I).

%*
#applicable(P, Imp, R)
(P, Imp) is an applicable intention from intention rule R (Def. 6).
*%
#show applicable(P, I, R) : _applicable(R, P, I).

%*
#reaction(P, R)
Reactive rule R applies and proposes plan P.
*%
#show reaction(P, R) : _reaction_rule(R, P).

%*
#selected(P, Imp, R)
The selected plan P, from rule R; Imp is its importance, or `none` when R is a
reactive rule. Absent when nothing applies (the running plan stays as it is).
*%
#show selected(P, I, R) : _selected(P, I, R).

%*
#inadmissible(C, Vars)
Constraint C is violated by the percept (only with _report_inadmissible).
*%
#show inadmissible(C, V) : _inadmissible(C, V).
