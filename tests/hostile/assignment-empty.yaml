# nothing assigned
