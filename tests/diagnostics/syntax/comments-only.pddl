; A file with only comments has no definition; the error sits at its start.
; expect: error[MD0005]@1:1 {{the file is empty}}
