% =============================================================================
% Step 5, selection along the candidates: the one stable model names the
% selected plan, without search. The default policy (chosen by measurement,
% specs/semantics.md); its rules ground only under _policy(aggregate).
%
% Every intention and reactive rule instance that could ever apply is a
% candidate, numbered by the compiler in the order of step 5 (_candidate/4,
% interface.lp); the selected plan is the first candidate that applies. The
% chain along the numbers is linear in the candidates, and no rule of it has
% an aggregate.
% =============================================================================

#program selection_order.

% - _candidate_key/4 ----------------------------------------------------------
% The order of step 5, as clingo's order of terms on Key: reactive rules first,
% by rule index, then plan; then intentions, by importance (the highest first),
% rule index, plan. Grounded once, by the compiler, over the instances that can
% be true (this program part is not part of the program a cycle solves).
_candidate_key((0, 0, R, P), R, P, none) :- _policy(aggregate), _reaction_rule(R, P).
_candidate_key((1, -I, R, P), R, P, I) :- _policy(aggregate), _applicable(R, P, I).

#program base.

% - _offered/1 ----------------------------------------------------------------
% Candidate N applies: its reactive rule's guard holds, or it is an applicable
% intention.
_offered(N) :- _policy(aggregate), _candidate(N, R, P, none), _reaction_rule(R, P).
_offered(N) :- _policy(aggregate), _candidate(N, R, P, I), _applicable(R, P, I).

% - _passed/1 -----------------------------------------------------------------
% Some candidate numbered before N applies.
_passed(N + 1) :- _offered(N), _candidate(N + 1, _, _, _).
_passed(N + 1) :- _passed(N), _candidate(N + 1, _, _, _).

% - _selected/3 ---------------------------------------------------------------
% The first candidate that applies is selected (importance `none` for a
% reactive rule).
_selected(P, I, R) :- _candidate(N, R, P, I), _offered(N), not _passed(N).
