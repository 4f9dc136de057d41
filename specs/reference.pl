/*  The reference semantics of the BDI architecture, in plain Prolog.

    Gottifredi, Tucat, Corbatta, Garcia, Simari: "A BDI Architecture for High Level Robot
    Deliberation" (2010), sections 4.1 to 4.4, written as directly from the definitions as we
    could, so that a reader can check each predicate against the paper (definition numbers in
    the comments) and against specs/semantics.md. `bdi compare` runs it beside the ASP engine
    and reports every cycle where the two disagree.

    An agent is a module, translated from the agent's .lp files by python/bdi/prolog.py:

      '@p'(...)                 the belief predicates of Def. 1 (every user predicate p gets
                                the prefix @, so that no name can clash with Prolog's own);
                                sensed predicates are dynamic, asserted each cycle
      '#sensed'(F, N)           the sensed predicates, as name and arity
      '#running'(P)             dynamic: the running plan, when there is one
      '#desire_rule'(I, D, Imp) holds when the justification of desire rule I holds (Def. 3)
      '#intention_rule'(R, K, P)
                                holds when the guard of intention rule R holds (Def. 5)
      '#reaction_rule'(R, P)    holds when the guard of reactive rule R holds
      '#violated'(C, Vars)      holds when the body of admissible-perception constraint C holds
                                for the bindings Vars (a '#tuple' of its variables, in order of
                                first appearance)

    Terms are Prolog terms, except for what Prolog lacks: clingo strings are '#str'(Text),
    tuples '#tuple'(...), negated constants and functions '#neg'(T), #inf and #sup '#inf' and
    '#sup'. Arithmetic in rules goes through clingo_eval/2, which follows clingo (integer
    division toward zero, remainder with the sign of the dividend, 32-bit wrap-around, and an
    undefined operation makes the rule instance fail, as clingo drops it).

    Protocol (serve/0): one term per line on standard input, one answer per line on standard
    output, prefixed "@@ ", in clingo's syntax so that Python reads it with clingo.parse_term.
*/

:- module(reference, [serve/0, cycle/5]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).

% --------------------------------------------------------------------------- the cycle (4.4)

%!  cycle(+Agent, +Percept, +Running, -Result, -Micros)
%   One deliberative cycle of section 4.4 for Agent (a module): Percept is the list of sensed
%   atoms (already prefixed), Running is none or some(Plan). Result is
%   result(JD, AI, Reactions, Selected, Violations) and Micros the time steps 1 to 5 took.
cycle(Agent, Percept, Running, result(JD, AI, Reactions, Selected, Violations), Micros) :-
    get_time(Start),
    update_percept(Agent, Percept, Running),          % step 1
    violations(Agent, Violations),                    % step 1: is the percept admissible?
    applicable_reactions(Agent, Reactions),           % step 2
    justified_desires(Agent, JD),                     % step 3
    applicable_intentions(Agent, JD, AI),             % step 4
    select_plan(Reactions, AI, Selected),             % step 5
    get_time(End),
    Micros is round((End - Start) * 1000000).
    % Step 6 (send the plan, set it as the running plan) is the caller's: the running plan
    % of the next cycle comes back as its Running argument.

%   Step 1: the perceived elements phi replace those of the last cycle (Def. 1). An agent
%   loaded in the incremental mode (load/3) takes the percept as a delta instead.
update_percept(Agent, Percept, Running) :-
    agent_tabling(Agent, incremental), !,
    update_percept_delta(Agent, Percept, Running).
update_percept(Agent, Percept, Running) :-
    forall(Agent:'#sensed'(F, N), ( functor(Atom, F, N), retractall(Agent:Atom) )),
    retractall(Agent:'#running'(_)),
    forall(member(Atom, Percept), assertz(Agent:Atom)),
    (   Running = some(Plan) -> assertz(Agent:'#running'(Plan)) ; true ),
    abolish_tables(Agent).                            % tabled beliefs depend on phi

%   The tabled anchor of the benchmarks abolishes its own tables only, so that it leaves the
%   incremental tables of an agent loaded beside it alone.
abolish_tables(Agent) :- agent_tabling(Agent, tabled), !, abolish_module_tables(Agent).
abolish_tables(_) :- abolish_all_tables.

%   The same step for the incremental anchor of the benchmarks: only the atoms that left
%   phi are retracted and only the new ones asserted, the running plan only when it changed,
%   and no table is abolished (incremental tabling invalidates the tables that depend on a
%   changed incremental dynamic predicate). The last percept asserted is kept, sorted, in
%   asserted_percept/2.
:- dynamic agent_tabling/2, asserted_percept/2.

update_percept_delta(Agent, Percept, Running) :-
    sort(Percept, New),
    (   retract(asserted_percept(Agent, Old)) -> true ; Old = [] ),
    ord_subtract(Old, New, Gone),
    ord_subtract(New, Old, Came),
    forall(member(Atom, Gone), retract(Agent:Atom)),
    forall(member(Atom, Came), assertz(Agent:Atom)),
    assertz(asserted_percept(Agent, New)),
    (   Agent:'#running'(Plan0) -> Was = some(Plan0) ; Was = none ),
    (   Was == Running
    ->  true
    ;   retractall(Agent:'#running'(_)),
        (   Running = some(Plan) -> assertz(Agent:'#running'(Plan)) ; true )
    ).

%   A percept is admissible iff the body of no admissible-perception constraint holds with
%   its actual beliefs; Violations lists each constraint and bindings that hold (none: the
%   percept is admissible). The cycle goes on either way, so that both engines are compared
%   on everything.
violations(Agent, Violations) :-
    findall(v(C, Vars), Agent:'#violated'(C, Vars), V0),
    sort(V0, Violations).

% --------------------------------------------------------------------------- beliefs (4.1)

%   Def. 2: h is an actual belief iff it is in phi or pi or derived by the rules of delta,
%   i.e. iff the goal Agent:h succeeds. Negation as failure is \+, always called on a ground
%   goal (the translator orders each body so); recursive predicates are tabled.
actual_belief(Agent, H) :- call(Agent:H).

% --------------------------------------------------------------------------- desires (4.2)

%   Def. 4: [D, Imp] is a justified desire iff some desire rule for D has a justification that
%   holds; a desire justified by several rules keeps the highest importance. JD holds one
%   entry per desire.
justified_desires(Agent, JD) :-
    findall(D, Agent:'#desire_rule'(_, D, _), Ds0),
    sort(Ds0, Ds),
    findall(D-Imp,
            ( member(D, Ds),
              aggregate_all(max(I), Agent:'#desire_rule'(_, D, I), Imp) ),
            JD).

% --------------------------------------------------------------------------- intentions (4.3)

%   Def. 6: intention rule R is applicable iff its guard holds (including its running-plan
%   precondition, which reads '#running'/1) and its desire K is justified, [K, Imp] in JD; the
%   applicable intention is (P, Imp). One entry per distinct (P, Imp, R).
applicable_intentions(Agent, JD, AI) :-
    findall(app(P, Imp, R),
            ( Agent:'#intention_rule'(R, K, P), memberchk(K-Imp, JD) ),
            AI0),
    sort(AI0, AI).

%   The reactive rules (empty K) applicable with the actual beliefs and the running plan.
applicable_reactions(Agent, Reactions) :-
    findall(R-P, Agent:'#reaction_rule'(R, P), Reactions0),
    sort(Reactions0, Reactions).

%   Selection (section 4.3): the first applicable reactive rule in rule order, if any; else
%   the applicable intentions of highest importance, the one of the earliest rule among them;
%   several instances of that rule tie-break to the plan smallest in clingo's term order.
select_plan(Reactions, _, selected(P, none, R)) :-
    Reactions = [_|_], !,
    findall(R0, member(R0-_, Reactions), Rules), min_list(Rules, R),
    findall(Q, member(R-Q, Reactions), Plans), clingo_min(Plans, P).
select_plan([], AI, selected(P, Imp, R)) :-
    AI = [_|_], !,
    findall(I, member(app(_, I, _), AI), Imps), max_list(Imps, Imp),
    findall(R0, member(app(_, Imp, R0), AI), Rules), min_list(Rules, R),
    findall(Q, member(app(Q, Imp, R), AI), Plans), clingo_min(Plans, P).
select_plan(_, _, none).

% --------------------------------------------------------------------------- clingo's term order

%   clingo orders terms differently from Prolog's standard order (specs/semantics.md):
%   #inf < integers < constants < negated constants < strings < functions and tuples < #sup;
%   functions: positive before negated, then arity, then name, then arguments in order.
clingo_min([T|Ts], Min) :- foldl(clingo_min2, Ts, T, Min).
clingo_min2(A, B, M) :- ( clingo_compare(<, A, B) -> M = A ; M = B ).

clingo_compare(Order, A, B) :-
    term_rank(A, RA, KA), term_rank(B, RB, KB),
    (   RA =\= RB -> compare(Order, RA, RB)
    ;   compare_key(RA, KA, KB, Order)
    ).

%   term_rank(+Term, -Rank, -Key): the class of a term and what orders it within the class.
term_rank('#inf', 0, 0) :- !.
term_rank('#sup', 6, 0) :- !.
term_rank(T, 1, T) :- integer(T), !.
term_rank('#str'(S), 4, S) :- !.
term_rank('#neg'(T), Rank, key(neg, Arity, Name, Args)) :- !,
    function_parts(T, Name, Args), length(Args, Arity),
    ( Arity =:= 0 -> Rank = 3 ; Rank = 5 ).
term_rank(T, Rank, key(pos, Arity, Name, Args)) :-
    function_parts(T, Name, Args), length(Args, Arity),
    ( Arity =:= 0 -> Rank = 2 ; Rank = 5 ).

function_parts('#tuple', '', []) :- !.
function_parts(T, Name, Args) :- atom(T), !, Name = T, Args = [].
function_parts(T, Name, Args) :-
    compound_name_arguments(T, F, Args0),
    ( F == '#tuple' -> Name = '', Args = Args0 ; Name = F, Args = Args0 ).

compare_key(1, A, B, Order) :- !, compare(Order, A, B).          % integers by value
compare_key(4, A, B, Order) :- !, compare(Order, A, B).          % strings by text
compare_key(_, key(SA, NA, FA, AA), key(SB, NB, FB, AB), Order) :-
    (   SA \== SB -> ( SA == pos -> Order = (<) ; Order = (>) )  % positive first
    ;   NA =\= NB -> compare(Order, NA, NB)                       % then arity
    ;   FA \== FB -> compare(Order, FA, FB)                       % then name
    ;   compare_args(AA, AB, Order)                               % then arguments
    ).
compare_key(_, 0, 0, =).

compare_args([], [], =).
compare_args([A|As], [B|Bs], Order) :-
    clingo_compare(O, A, B),
    ( O == (=) -> compare_args(As, Bs, Order) ; Order = O ).

% --------------------------------------------------------------------------- clingo's builtins

%!  '#cmp'(+Op, +A, +B): a comparison literal of a rule body (Op one of eq, ne, lt, gt, le,
%   ge for clingo's =, !=, <, >, <=, >=), in clingo's order of terms.
'#cmp'(Op, A, B) :- clingo_compare(O, A, B), holds(Op, O).
holds(eq, =).
holds(ne, <).
holds(ne, >).
holds(lt, <).
holds(gt, >).
holds(le, <).
holds(le, =).
holds(ge, >).
holds(ge, =).

%!  '#eval'(+Expr, -Value): evaluate a term with arithmetic as clingo does; fails when clingo
%   finds the operation undefined (a non-integer operand, division by zero).
'#eval'(E, V) :- clingo_eval(E, V).

clingo_eval(X, X) :- integer(X), !.
clingo_eval('#add'(A, B), V) :- !, ints(A, B, X, Y), wrap(X + Y, V).
clingo_eval('#sub'(A, B), V) :- !, ints(A, B, X, Y), wrap(X - Y, V).
clingo_eval('#mul'(A, B), V) :- !, ints(A, B, X, Y), wrap(X * Y, V).
clingo_eval('#div'(A, B), V) :- !, ints(A, B, X, Y), Y =\= 0, wrap(X // Y, V).
clingo_eval('#mod'(A, B), V) :- !, ints(A, B, X, Y), Y =\= 0, wrap(X rem Y, V).
clingo_eval('#pow'(A, B), V) :- !, ints(A, B, X, Y),
    (   Y >= 0 -> wrap(X ^ Y, V)
    ;   X =\= 0, V = 0                        % clingo: a negative exponent gives 0
    ).                                        % (even for 1 and -1); 0 ** -1 is undefined
clingo_eval('#and'(A, B), V) :- !, ints(A, B, X, Y), V is X /\ Y.
clingo_eval('#or'(A, B), V) :- !, ints(A, B, X, Y), V is X \/ Y.
clingo_eval('#xor'(A, B), V) :- !, ints(A, B, X, Y), V is X xor Y.
clingo_eval('#abs'(A), V) :- !, clingo_eval(A, X), integer(X), wrap(abs(X), V).
clingo_eval('#compl'(A), V) :- !, clingo_eval(A, X), integer(X), V is \ X.
clingo_eval('#minus'(A), V) :- !, clingo_eval(A, X), negate(X, V).
clingo_eval(T, T) :- atom(T), !.
clingo_eval('#str'(S), '#str'(S)) :- !.
clingo_eval(T, V) :-
    compound(T), !,
    compound_name_arguments(T, F, Args), maplist(clingo_eval, Args, Vs),
    compound_name_arguments(V, F, Vs).

%   Unary minus: on an integer, arithmetic; on a constant or function, clingo's sign flip.
negate(X, V) :- integer(X), !, wrap(-X, V).
negate('#neg'(F), F) :- !.
negate(X, '#neg'(X)) :- atom(X), X \== '#tuple', X \== '#inf', X \== '#sup', !.
negate(X, '#neg'(X)) :- compound(X), \+ functor(X, '#str', 1), \+ functor(X, '#tuple', _).

ints(A, B, X, Y) :- clingo_eval(A, X), integer(X), clingo_eval(B, Y), integer(Y).

%   clingo's integers are 32-bit and wrap around.
wrap(Expr, V) :- W is Expr, R is ((W + 2147483648) mod 4294967296) - 2147483648, V = R.

%!  '#interval'(+Low, +High, -X): X = Low..High in a body.
'#interval'(L, H, X) :- clingo_eval(L, A), integer(A), clingo_eval(H, B), integer(B),
    ( var(X) -> true ; integer(X) ), between(A, B, X).

%!  '#aggregate'(+Function, +Tuples, -Value): the value of #count, #sum, #sum+, #min, #max over
%   the set of distinct tuples (each a list whose first element is the weight).
'#aggregate'(Function, Tuples0, Value) :-
    sort(Tuples0, Tuples),
    aggregate_value(Function, Tuples, Value).
aggregate_value(count, Tuples, N) :- length(Tuples, N).
aggregate_value(sum, Tuples, S) :-
    findall(W, ( member([W|_], Tuples), integer(W) ), Ws), sum_list(Ws, S0), wrap(S0, S).
aggregate_value(sum_plus, Tuples, S) :-
    findall(W, ( member([W|_], Tuples), integer(W), W > 0 ), Ws), sum_list(Ws, S0), wrap(S0, S).
aggregate_value(min, Tuples, M) :-
    findall(W, member([W|_], Tuples), Ws), ( Ws == [] -> M = '#sup' ; clingo_min(Ws, M) ).
aggregate_value(max, Tuples, M) :-
    findall(W, member([W|_], Tuples), Ws),
    ( Ws == [] -> M = '#inf' ; foldl(clingo_max2, Ws, '#inf', M) ).
clingo_max2(A, B, M) :- ( clingo_compare(>, A, B) -> M = A ; M = B ).

% --------------------------------------------------------------------------- clingo's syntax

%!  write_clingo(+Term): write a term as clingo prints symbols (no spaces).
write_clingo(T) :- integer(T), !, write(T).
write_clingo('#inf') :- !, write('#inf').
write_clingo('#sup') :- !, write('#sup').
write_clingo('#str'(S)) :- !, atom_codes(S, Cs), write('"'), maplist(write_string_code, Cs),
    write('"').
write_clingo('#neg'(T)) :- !, write('-'), write_clingo(T).
write_clingo('#tuple') :- !, write('()').
write_clingo(T) :- atom(T), !, write(T).
write_clingo(T) :-
    compound_name_arguments(T, F, Args),
    (   F == '#tuple'
    ->  write('('), write_args(Args), ( Args = [_] -> write(',') ; true ), write(')')
    ;   write(F), write('('), write_args(Args), write(')')
    ).
write_args([A]) :- !, write_clingo(A).
write_args([A|As]) :- write_clingo(A), write(','), write_args(As).
write_string_code(0'") :- !, write('\\"').
write_string_code(0'\\) :- !, write('\\\\').
write_string_code(0'\n) :- !, write('\\n').
write_string_code(C) :- put_char(C).

write_list(Goal, Xs) :- write('('), write_items(Goal, Xs), write(')').
write_items(_, []).
write_items(Goal, [X]) :- !, call(Goal, X), write(',').
write_items(Goal, [X|Xs]) :- call(Goal, X), write(','), write_items(Goal, Xs).

write_justified(D-I) :- write('j('), write_clingo(D), write(','), write(I), write(')').
write_applicable(app(P, I, R)) :-
    write('a('), write_clingo(P), format(",~w,~w)", [I, R]).
write_reaction(R-P) :- write('r('), write_clingo(P), format(",~w)", [R]).
write_selected(none) :- write(none).
write_selected(selected(P, I, R)) :-
    write('s('), write_clingo(P), format(",~w,~w)", [I, R]).

write_violation(v(C, Vars)) :- format("v(~w,", [C]), write_clingo(Vars), write(')').

write_result(result(JD, AI, Reactions, Selected, Violations), Micros) :-
    write('result('),
    write_list(write_justified, JD), write(','),
    write_list(write_applicable, AI), write(','),
    write_list(write_reaction, Reactions), write(','),
    write_selected(Selected), write(','),
    write_list(write_violation, Violations), format(",~w)", [Micros]).

% --------------------------------------------------------------------------- the server

%!  serve: answer requests from python/bdi/reference.py until end of input.
serve :-
    set_prolog_flag(toplevel_print_anon, false),
    repeat,
    catch(read_term(user_input, Request, []), E, (answer_error(E), fail)),
    (   Request == end_of_file
    ->  !
    ;   catch(handle(Request), E, answer_error(E)) -> fail
    ;   answer_error(failed(Request)), fail
    ).

handle(load(Agent, File)) :-
    handle(load(Agent, File, reference)).
handle(load(Agent, File, Tabling)) :-
    % Tabling: reference, tabled or incremental, as the translation was made
    load_files(Agent:File, [silent(true)]),
    retractall(agent_tabling(Agent, _)),
    retractall(asserted_percept(Agent, _)),
    assertz(agent_tabling(Agent, Tabling)),
    answer(write(ok)).
handle(cycle(Agent, Percept, Running)) :-
    cycle(Agent, Percept, Running, Result, Micros),
    answer(write_result(Result, Micros)).
handle(beliefs(Agent, Signatures)) :-
    findall(H, ( member(F/N, Signatures), functor(H, F, N), actual_belief(Agent, H) ), Hs0),
    sort(Hs0, Hs),
    answer(write_beliefs(Hs)).
handle(repeat_cycles(Agent, Cycles)) :-
    % timing only: run each (Percept, Running) pair once, answer the times inside Prolog
    findall(M, ( member(c(P, R), Cycles), cycle(Agent, P, R, _, M) ), Ms),
    answer(( write('times('), write_list(write, Ms), write(')') )).
handle(ping) :- answer(write(pong)).

write_beliefs(Hs) :- write('beliefs('), write_list(write_belief, Hs), write(')').
write_belief(H) :-
    H =.. [F|Args], atom_concat('@', Name, F),
    (   Args == [] -> write(Name) ; compound_name_arguments(T, Name, Args), write_clingo(T) ).

answer(Goal) :- write('@@ '), call(Goal), nl, flush_output.

answer_error(E) :-
    format(atom(Text), "~q", [E]),
    format("@@ error ~w~n", [Text]), flush_output.
