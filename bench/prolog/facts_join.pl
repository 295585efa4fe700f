% facts_join: 10,000 facts event(I, Type, T); pairs of distinct events at the same time
% (a two-goal join on T plus a negation), 500 times.
:- dynamic event/3.
make_events(N) :- between(1, N, I), T is I // 2, K is I mod 3, nth0(K, [start, stop, move], Type),
    assertz(event(I, Type, T)), fail.
make_events(_).
pairs(N) :- findall(I, (event(I, _, T), event(J, _, T), \+ I == J), L), length(L, N).
bench(Count) :- between(1, Count, _), pairs(_), fail.
bench(_).
:- initialization(main, main).
main :- make_events(10000), bench(500), pairs(N), format("~w~n", [N]).
% => 9998
