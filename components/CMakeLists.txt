# components added below
