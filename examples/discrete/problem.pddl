; The vault is walled off: the parcel there cannot be fetched, so the goal asks for the others.
(define (problem deliveries) (:domain grid-delivery)
  (:objects start dock office vault - place letter box - parcel)
  (:init (Place start) (Place dock) (Place office) (Place vault)
         (At start) (ParcelAt letter dock) (ParcelAt box office) (Free)
         (= (total-cost) 0))
  (:goal (and (ParcelAt letter office) (ParcelAt box start)))
  (:metric minimize (total-cost)))
