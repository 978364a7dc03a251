tvmpc_add_subfolders()
