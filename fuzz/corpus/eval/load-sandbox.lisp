(load "/etc/passwd")
