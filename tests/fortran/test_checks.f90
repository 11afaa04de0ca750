! The Fortran host tests' assertions: print what failed (with the library's last error for a status) and stop
! with exit status 1.
module fpk_test_checks
  use, intrinsic :: iso_c_binding, only: c_int
  use fillerpack, only: FPK_OK, fpk_status_name, fpk_last_error_message
  implicit none
  private
  public :: check, check_status

contains

  subroutine check_status(status, what)
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: what
    if (status /= FPK_OK) then
      write (*, '(a)') "FAILED: " // what // " returned " // fpk_status_name(status) // ": " // &
                       fpk_last_error_message()
      error stop 1
    end if
  end subroutine check_status

  subroutine check(cond, what)
    logical, intent(in) :: cond
    character(len=*), intent(in) :: what
    if (.not. cond) then
      write (*, '(a)') "FAILED: " // what
      error stop 1
    end if
  end subroutine check

end module fpk_test_checks
