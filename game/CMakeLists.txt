# game executables
