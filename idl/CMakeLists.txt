# IDL topic types (issue 2): generated once into the static library tvmpc_msgs
