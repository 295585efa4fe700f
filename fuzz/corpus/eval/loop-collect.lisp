(loop for i from 1 to 10 when (evenp i) collect (* i i))
