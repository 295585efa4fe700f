% facts_scan: the same 10,000 facts, scanned with a negation whose goal binds no argument,
% 1000 times.
:- dynamic event/3.
make_events(N) :- between(1, N, I), T is I // 2, K is I mod 3, nth0(K, [start, stop, move], Type),
    assertz(event(I, Type, T)), fail.
make_events(_).
moving(N) :- findall(I, (event(I, Type, _), \+ Type == move), L), length(L, N).
bench(Count) :- between(1, Count, _), moving(_), fail.
bench(_).
:- initialization(main, main).
main :- make_events(10000), bench(1000), moving(N), format("~w~n", [N]).
% => 6667
