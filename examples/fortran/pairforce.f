C     PAIRFORCE: contact force between two eggs, or an egg and a wall,
C     in the fixed source form of old DEM codes, which can USE the
C     module like any other code.  Linear spring-dashpot normal force,
C     Coulomb friction on a viscous tangential force.
C
C     C      contact from EGG_CONTACT_QUERY or EGG_WALL_QUERY
C     X1,V1,W1  mass centre, velocity, angular velocity of body 1
C     X2,V2,W2  the same of body 2 (zero for a wall)
C     XKN,CN,CT,XMU  stiffness, normal and tangential damping, friction
C     F      force on body 2 (body 1 gets -F)
C     T1,T2  torques about the two mass centres
      SUBROUTINE PAIRFORCE(C, X1, V1, W1, X2, V2, W2, XKN, CN, CT, XMU,
     &                     F, T1, T2)
      USE EGGCONTACT
      IMPLICIT NONE
      TYPE(EGG_CONTACT) C
      DOUBLE PRECISION X1(2), V1(2), W1, X2(2), V2(2), W2
      DOUBLE PRECISION XKN, CN, CT, XMU, F(2), T1, T2
      DOUBLE PRECISION R1(2), R2(2), VR(2), VN, VT, FN, FT, TX, TY
C
      F(1) = 0.0D0
      F(2) = 0.0D0
      T1 = 0.0D0
      T2 = 0.0D0
      IF (C%TOUCHING .EQ. 0) RETURN
C     lever arms from the mass centres to the contact point
      R1(1) = C%POINT(1) - X1(1)
      R1(2) = C%POINT(2) - X1(2)
      R2(1) = C%POINT(1) - X2(1)
      R2(2) = C%POINT(2) - X2(2)
C     velocity of body 2 relative to body 1 at the contact point
      VR(1) = (V2(1) - W2*R2(2)) - (V1(1) - W1*R1(2))
      VR(2) = (V2(2) + W2*R2(1)) - (V1(2) + W1*R1(1))
      VN = VR(1)*C%NORMAL(1) + VR(2)*C%NORMAL(2)
      TX = -C%NORMAL(2)
      TY = C%NORMAL(1)
      VT = VR(1)*TX + VR(2)*TY
C     normal force pushes body 2 away along the normal, never pulls
      FN = XKN*C%OVERLAP - CN*VN
      IF (FN .LT. 0.0D0) FN = 0.0D0
      FT = -CT*VT
      IF (ABS(FT) .GT. XMU*FN) FT = SIGN(XMU*FN, FT)
      F(1) = FN*C%NORMAL(1) + FT*TX
      F(2) = FN*C%NORMAL(2) + FT*TY
C     torques: body 2 gets F at R2, body 1 gets -F at R1
      T2 = R2(1)*F(2) - R2(2)*F(1)
      T1 = -(R1(1)*F(2) - R1(2)*F(1))
      RETURN
      END
