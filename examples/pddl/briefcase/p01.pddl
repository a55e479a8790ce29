(define (problem briefcase-1)
  (:domain briefcase)
  (:objects home office shop - location
            dictionary paycheck ring - portable
            spare - key)
  (:init (is-at home) (at dictionary home) (at paycheck office) (at ring shop) (at spare office)
         (downhill home office) (downhill office shop) (downhill shop home)
         (valuable paycheck) (valuable ring) (key-for-case spare))
  (:goal (and (at paycheck home) (at ring home) (at dictionary office)
              (forall (?p - portable) (not (in ?p))) (locked))))
