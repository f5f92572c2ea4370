; Names with control characters (bytes below 0x20 other than the white space between
; tokens, DEL, and the C1 controls U+0080-U+009F in UTF-8): one error per name, with the name
; escaped in the message, never raw. The name stays one name, so it is not also undeclared.
; Form feed and vertical tab are white space: they separate `p` and `q` below.
; expect: error[MD0019]@+2:17 {{the name 'd\x1bx' holds a control character}}
; expect: note@+1 {{names are printable ASCII}}
(define (domain dx)
  (:requirements :strips :typing)
  ; expect: error[MD0019]@+2:11 {{the name 'thing\x7f' holds a control character}}
  ; expect: note@+1 {{names are printable ASCII}}
  (:types thing)
  (:predicates (p ?x) (q ?x))
  ; expect: error[MD0019]@+2:12 {{the name 'go\u0085on' holds a control character}}
  ; expect: note@+1 {{names are printable ASCII}}
  (:action goon :parameters (?x) :precondition (p?x) :effect (and (q?x) (not (p ?x)))))
