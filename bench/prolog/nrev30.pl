% nrev30: naive reverse of a 30-element list, 100,000 times (496 inferences each).
app([], L, L).
app([H|T], L, [H|R]) :- app(T, L, R).
nrev([], []).
nrev([H|T], R) :- nrev(T, RT), app(RT, [H], R).
range(N, N, [N]) :- !.
range(I, N, [I|T]) :- J is I + 1, range(J, N, T).
bench(Count) :- range(1, 30, L), between(1, Count, _), nrev(L, _), fail.
bench(_).
:- initialization(main, main).
main :- bench(100000), range(1, 30, L), nrev(L, [First|_]), format("~w~n", [First]).
% => 30
