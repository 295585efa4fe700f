% queens8: all 92 solutions of the 8-queens problem, 100 times.
queens(N, Qs) :- numlist(1, N, Ns), place(Ns, [], Qs).
place([], Qs, Qs).
place(Unplaced, Safe, Qs) :- sel(Unplaced, Rest, Q), safe(Safe, Q, 1), place(Rest, [Q|Safe], Qs).
safe([], _, _).
safe([Y|Ys], X, D) :- X =\= Y + D, X =\= Y - D, D1 is D + 1, safe(Ys, X, D1).
sel([X|Xs], Xs, X).
sel([Y|Ys], [Y|Zs], X) :- sel(Ys, Zs, X).
bench(Count) :- between(1, Count, _), queens(8, _), fail.
bench(_).
:- initialization(main, main).
main :- bench(100), findall(Q, queens(8, Q), All), length(All, N), format("~w~n", [N]).
% => 92
