% facts_full_scan: the same 10,000 facts, under a negation whose goal binds no argument of
% event at call time, so no index applies and every clause head is tried, 1000 times.
:- dynamic event/3.
make_events(N) :- between(1, N, I), T is I // 2, K is I mod 3, nth0(K, [start, stop, move], Type),
    assertz(event(I, Type, T)), fail.
make_events(_).
none_late :- \+ (event(_, _, T), T > 5000).
bench(Count) :- between(1, Count, _), none_late, fail.
bench(_).
:- initialization(main, main).
main :- make_events(10000), bench(1000), none_late, findall(T, event(_, _, T), Ts), length(Ts, N),
    format("~w~n", [N]).
% => 10000
